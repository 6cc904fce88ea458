// The versions page of a course quiz: an instructor publishes version 1, then a version 2 that adds a question
// and changes another's prompt, and reads on /authoring/quizzes/<id>/versions the list (newest first, who, note,
// questions, points) and what changed from 1 to 2, and from 2 to the draft.
import { expect, test } from "../../fixtures.ts";
import { signInPage, uniqueName } from "../quiz/quiz-page.ts";

test("an instructor reads a quiz's versions and what changed between them", async ({ page }) => {
  const who = uniqueName("Vera");
  await signInPage(page, who, "instructor");
  const api = page.request;
  const made = await api.post("/api/authoring/quizzes", { data: { title: uniqueName("Versioned") } });
  expect(made.status()).toBe(201);
  const { id } = (await made.json()) as { id: string };
  const base = `/api/authoring/quizzes/${id}`;
  const save = async (questions: unknown[]) => {
    const d = (await (await api.get(base)).json()) as { draft: Record<string, unknown>; draftUpdatedAt: string };
    const res = await api.put(`${base}/draft`, {
      data: { draft: { ...d.draft, questions }, baseUpdatedAt: d.draftUpdatedAt },
    });
    expect(res.status()).toBe(200);
  };
  const q1 = { id: "q1", kind: "text", prompt: "What does a transfer function do?", points: 2 };
  await save([q1]);
  expect((await api.post(`${base}/publish`, { data: { note: "first try" } })).status()).toBe(201);
  await save([
    { ...q1, prompt: "What does a transfer function map values to?" },
    { id: "q2", kind: "text", title: "Isovalue", prompt: "What is an isovalue?", points: 3 },
  ]);
  expect((await api.post(`${base}/publish`, { data: { note: "added q2" } })).status()).toBe(201);
  await save([{ ...q1, prompt: "What does a transfer function map values to?" }]);

  await page.goto(`/authoring/quizzes/${id}/versions`);
  const table = page.getByTestId("versions-table");
  await expect(table.getByRole("row")).toHaveCount(3);
  const newest = table.getByRole("row").nth(1);
  await expect(newest.getByRole("rowheader")).toHaveText("2current");
  await expect(newest.getByRole("cell")).toContainText([/./, who, "added q2", "2", "5"]);
  await expect(table.getByRole("row").nth(2).getByRole("cell").nth(2)).toHaveText("first try");

  await table.getByRole("link", { name: "Changes from version 1 to version 2" }).click();
  await expect(page).toHaveURL(/\?from=1&to=2$/);
  const diff = page.getByTestId("version-diff");
  await expect(diff.getByText("2 questions differ, 0 unchanged.", { exact: false })).toBeVisible();
  const changed = diff.getByRole("region", { name: "q1: changed" });
  await expect(changed.getByRole("row", { name: /prompt/ }).getByRole("cell")).toHaveText([
    "What does a transfer function do?",
    "What does a transfer function map values to?",
  ]);
  await expect(diff.getByRole("region", { name: "Isovalue: added" })).toBeVisible();

  await page.getByRole("link", { name: "see what changed since version 2" }).click();
  await expect(page).toHaveURL(/\?from=2&to=draft$/);
  await expect(page.getByTestId("version-diff").getByRole("region", { name: "Isovalue: removed" })).toBeVisible();

  // The picker compares any two.
  await page.getByLabel("Compare", { exact: true }).selectOption("1");
  await page.getByLabel("with", { exact: true }).selectOption("draft");
  await page.getByRole("button", { name: "Show the changes" }).click();
  await expect(page).toHaveURL(/\?from=1&to=draft$/);
  await expect(page.getByTestId("version-diff").getByRole("region", { name: "q1: changed" })).toBeVisible();
});
