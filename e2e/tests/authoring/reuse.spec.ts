// Reuse in the browser: an instructor imports a quiz file (a broken one first, whose problems are listed with their
// lines), copies a shipped question into it from the question bank after previewing it, and downloads the draft as
// YAML, QTI 2.1 and Moodle XML from the quiz list's export menu.
import { expect, test } from "../../fixtures.ts";
import { signInPage, uniqueName } from "../quiz/quiz-page.ts";

const quizFile = (title: string, points: number) =>
  [
    "schemaVersion: 1",
    "id: from-a-file",
    `title: ${title}`,
    "questions:",
    "  - id: q1",
    "    kind: text",
    `    points: ${points}`,
    "    prompt: Why do isosurfaces need an isovalue?",
    "",
  ].join("\n");

test("an instructor imports a quiz file, copies a question from the bank and exports the quiz", async ({
  page,
  consoleErrors,
}) => {
  await signInPage(page, uniqueName("Ira"), "instructor");
  await page.goto("/authoring");
  await expect(page.getByRole("heading", { level: 1, name: /^Your quizzes in / })).toBeVisible();
  const title = uniqueName("Imported quiz");
  const picker = page.getByLabel("Import a quiz file…");

  await picker.setInputFiles({ name: "broken.yaml", mimeType: "text/yaml", buffer: Buffer.from(quizFile(title, 0)) });
  const problems = page.getByRole("list", { name: "Problems in broken.yaml" });
  await expect(problems.getByRole("listitem")).toHaveText([
    "Line 7: questions[0].points: Too small: expected number to be >0",
  ]);

  // The refused import is a 422 the browser logs; that one is expected, nothing else is.
  expect(consoleErrors.filter((e) => /status of 422/.test(e))).toHaveLength(1);
  consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !/status of 422/.test(e)));
  await picker.setInputFiles({ name: "quiz.yaml", mimeType: "text/yaml", buffer: Buffer.from(quizFile(title, 5)) });
  await expect(page).toHaveURL(/\/authoring\/quizzes\/c-[0-9a-z]{10}$/);
  const quizId = new URL(page.url()).pathname.split("/")[3]!;
  await expect(page.getByRole("heading", { level: 1, name: title })).toBeVisible();

  await page.getByRole("button", { name: "Copy from the question bank…" }).click();
  const dialog = page.getByRole("dialog", { name: "Copy questions from the question bank" });
  await dialog.getByLabel("Course").selectOption({ label: "Shipped with VolumeVisual" });
  // By id: other suites sharing the database sync quizzes that copy the paper quiz's title.
  await dialog.getByLabel("Quiz").selectOption("volumevisual-paper");
  await dialog.getByRole("button", { name: "Preview Q2", exact: true }).click();
  await expect(dialog.getByRole("region", { name: "Preview of Q2", exact: true })).toContainText(
    "How many samples at most",
  );
  await dialog.getByRole("checkbox", { name: /^Q2 · single choice · 100 points/ }).check();
  await dialog.getByRole("button", { name: "Copy 1 question" }).click();
  await expect(dialog).toBeHidden();
  const list = page.getByRole("navigation", { name: "Questions" });
  await expect(list.getByRole("listitem")).toHaveText([/^1\. q1Text answer/, /^2\. Q2Single choice · 100 pts/]);
  const draft = (await (await page.request.get(`/api/authoring/quizzes/${quizId}`)).json()) as {
    draft: { questions: { id: string }[] };
  };
  expect(draft.draft.questions.map((q) => q.id)).toEqual(["q1", "q2"]);

  await page.goto("/authoring");
  const row = page.getByRole("row", { name: new RegExp(title) });
  await row.getByRole("button", { name: "Export", exact: true }).click();
  await expect(row.getByRole("dialog", { name: "Export" })).toBeVisible();
  await expect(row.getByText("No published version yet.")).toBeVisible();
  await expect(row.getByText(/parameter tasks are left out/)).toBeVisible();
  const links = ["YAML of the draft", "QTI 2.1 of the draft", "Moodle XML of the draft"].map((name) =>
    row.getByRole("link", { name }),
  );
  await expect(links[0]!).toHaveAttribute("href", `/api/authoring/quizzes/${quizId}/export.yaml`);
  const yaml = await (await page.request.get(`/api/authoring/quizzes/${quizId}/export.yaml`)).text();
  expect(yaml).toContain(`id: ${quizId}\ntitle: ${title}\n`);
  expect(yaml).toContain("  - id: q2\n    title: Q2\n    kind: single-choice\n");
  await expect(links[1]!).toHaveAttribute("href", `/api/authoring/quizzes/${quizId}/export.qti.zip`);
  const qti = await page.request.get(`/api/authoring/quizzes/${quizId}/export.qti.zip`);
  expect([qti.status(), qti.headers()["content-type"]]).toEqual([200, "application/zip"]);
  await expect(links[2]!).toHaveAttribute("href", `/api/authoring/quizzes/${quizId}/export.moodle.xml`);
  const moodle = await (await page.request.get(`/api/authoring/quizzes/${quizId}/export.moodle.xml`)).text();
  expect([...moodle.matchAll(/<question type="(\w+)">/g)].map((m) => m[1])).toEqual([
    "category",
    "essay",
    "multichoice",
  ]);
});
