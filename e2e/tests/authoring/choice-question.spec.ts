// An instructor writes a quiz in the browser: a multiple-choice question with per-option feedback and a text
// question, tries them in the live preview (the student's own player components), fixes an issue the editor
// shows, and publishes version 1, which is then one of the installed quizzes (GET /api/quizzes). A TA of the same
// course gets no editor, on the page or from the API.
import { expect, test } from "../../fixtures.ts";
import { signIn, signInPage, uniqueName } from "../quiz/quiz-page.ts";

test("an instructor writes, previews, fixes and publishes a quiz; a TA gets no editor", async ({ page, browser }) => {
  await signInPage(page, uniqueName("Ada"), "instructor");
  await page.goto("/");
  await page.getByRole("navigation", { name: "Main" }).getByRole("link", { name: "Author quizzes" }).click();
  await expect(page.getByRole("heading", { level: 1, name: /^Your quizzes in / })).toBeVisible();

  const title = uniqueName("Transfer functions");
  await page.getByLabel("Title of a new quiz").fill(title);
  await page.getByRole("button", { name: "New quiz" }).click();
  await expect(page).toHaveURL(/\/authoring\/quizzes\/[a-z0-9_-]+/);
  const quizId = new URL(page.url()).pathname.split("/")[3]!;
  await expect(page.getByRole("heading", { level: 1, name: title })).toBeVisible();
  await expect(page.getByText("No issues: the draft can be published.")).toBeVisible();

  // A multiple-choice question with feedback on an option.
  await page.getByRole("button", { name: "+ Multiple choice" }).click();
  await expect(page.getByRole("heading", { name: "Question 2 (Multiple choice)" })).toBeVisible();
  await page.getByLabel("Prompt", { exact: true }).fill("Which transfer function nodes make the casing visible?");
  await page.getByLabel("Text of option 1").fill("An opacity peak at the casing's value");
  await page.getByLabel("Text of option 2").fill("A color node at the casing's value");
  await page.getByLabel("Text of option 3").fill("Zero opacity everywhere");
  await page
    .getByLabel(/^Feedback on option 3/)
    .fill("With **zero** opacity, $\\alpha(v) = 0$, nothing is shown at all.");
  await page.getByRole("radio", { name: /^All or nothing/ }).check();

  // The preview is the student's panel: its options, the rule in the student's words, and after release the
  // feedback of what was chosen.
  const preview = page.getByRole("region", { name: "Preview: as the student sees it" });
  await expect(preview.getByText("Which transfer function nodes make the casing visible?")).toBeVisible();
  await expect(preview.getByText("Points only for exactly the right set of options.")).toBeVisible();
  await preview.getByRole("checkbox", { name: "Zero opacity everywhere" }).check();
  await expect(preview.getByText("Feedback on “Zero opacity everywhere”")).toBeVisible();
  await expect(preview.locator("strong", { hasText: "zero" })).toBeVisible();
  // KaTeX lays its glyphs out with inline styles, which the page's style-src 'self' refuses from HTML; RichText
  // applies them through the CSSOM (lib/rich-text/inline-styles.ts), so the math is laid out and no CSP violation
  // reaches the console (the fixture fails the test on one).
  const math = preview.locator(".katex").first();
  await expect(math).toBeVisible();
  expect(
    await math
      .locator(".katex-strut")
      .first()
      .evaluate((el) => (el as HTMLElement).style.height),
  ).toMatch(/em$/);
  await expect(preview.getByText(/^Correct: .*An opacity peak/)).toBeVisible();

  // A text question with a rubric item; emptying its prompt is an issue shown beside the field and in the list.
  await page.getByRole("button", { name: "+ Text answer" }).click();
  await expect(page.getByRole("heading", { name: "Question 3 (Text answer)" })).toBeVisible();
  await page.getByRole("button", { name: "+ Add a rubric item" }).click();
  await page.getByLabel("Description of item 1").fill("Names both materials");
  const prompt = page.getByLabel("Prompt", { exact: true });
  await prompt.fill("");
  const summary = page.getByRole("region", { name: /issue keeps the draft from being published/ });
  await expect(summary.getByRole("listitem")).toHaveCount(1);
  await expect(prompt).toHaveAttribute("aria-invalid", "true");
  await page.getByRole("button", { name: /^1\. q1 / }).click();
  await summary.getByRole("button", { name: /^q3, prompt:/ }).click();
  await expect(page.getByLabel("Prompt", { exact: true })).toBeFocused();
  await page.getByLabel("Prompt", { exact: true }).fill("Why does the engine block need two opacity peaks?");
  await expect(page.getByText("No issues: the draft can be published.")).toBeVisible();
  await expect(preview.getByRole("textbox", { name: "Your answer" })).toBeVisible();

  // Reordering by keyboard keeps the focus on the moved question; a removed question comes back with Undo.
  const list = page.getByRole("navigation", { name: "Questions" });
  const items = list.getByRole("listitem");
  await list.getByRole("button", { name: /^3\. q3 / }).press("Alt+ArrowUp");
  await expect(list.getByRole("button", { name: /^2\. q3 / })).toBeFocused();
  await expect(items).toHaveText([/^1\. q1/, /^2\. q3/, /^3\. q2/]);
  await page.keyboard.press("Alt+ArrowDown");
  await expect(items).toHaveText([/^1\. q1/, /^2\. q2/, /^3\. q3/]);
  await list.getByRole("button", { name: "Remove q1" }).click();
  await expect(items).toHaveText([/^1\. q2/, /^2\. q3/]);
  await list.getByRole("button", { name: "Undo" }).click();
  await expect(items).toHaveText([/^1\. q1/, /^2\. q2/, /^3\. q3/]);
  await expect(page.getByText("All changes saved.")).toBeVisible();

  // What the server holds is what was typed.
  const draft = (await (await page.request.get(`/api/authoring/quizzes/${quizId}`)).json()) as {
    draft: { questions: { id: string; kind: string; options?: { feedback?: string }[]; rubricItems?: unknown[] }[] };
    issues: unknown[];
  };
  expect(draft.issues).toEqual([]);
  expect(draft.draft.questions.map((q) => [q.id, q.kind])).toEqual([
    ["q1", "single-choice"],
    ["q2", "multiple-choice"],
    ["q3", "text"],
  ]);
  expect(draft.draft.questions[1]!.options![2]!.feedback).toBe(
    "With **zero** opacity, $\\alpha(v) = 0$, nothing is shown at all.",
  );
  expect(draft.draft.questions[2]!.rubricItems).toEqual([{ points: 1, description: "Names both materials" }]);

  await page.getByRole("button", { name: "Publish…" }).click();
  const dialog = page.getByRole("dialog", { name: "Publish the quiz" });
  await dialog.getByLabel("Note for the version list (optional)").fill("First version");
  await dialog.getByRole("button", { name: "Publish", exact: true }).click();
  await expect(page.getByRole("heading", { name: "Published version 1" })).toBeVisible();
  await expect(page.getByRole("link", { name: "See the versions and what changed" })).toHaveAttribute(
    "href",
    `/authoring/quizzes/${quizId}/versions`,
  );
  await page.getByRole("button", { name: "Done" }).click();
  await expect(page.getByText(/^Version 1 published/)).toBeVisible();

  const installed = (await (await page.request.get("/api/quizzes")).json()) as {
    quizzes: { id: string; title: string; questionCount: number; maxScore: number }[];
  };
  expect(installed.quizzes.find((q) => q.id === quizId)).toMatchObject({ title, questionCount: 3, maxScore: 8 });

  // A TA of the course: no link, no editor, and the API refuses the draft.
  const ta = await signIn(browser, uniqueName("Tess"), "ta");
  await ta.page.goto(`/authoring/quizzes/${quizId}`);
  await expect(ta.page.getByRole("heading", { name: "Only instructors author quizzes" })).toBeVisible();
  await expect(ta.page.getByRole("link", { name: "Author quizzes" })).toHaveCount(0);
  await expect(ta.page.getByLabel("Prompt", { exact: true })).toHaveCount(0);
  expect((await ta.request.get(`/api/authoring/quizzes/${quizId}`)).status()).toBe(403);
  await ta.context.close();
});
