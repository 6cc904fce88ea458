// Outside an LMS: an instructor places a shipped quiz in the demo course from the home page, with a title and a due
// date; a student of the course then finds it on their home page, not started, and opens it; a TA finds its
// grading dashboard there.
import { expect, test } from "../../fixtures.ts";
import { PAPER_QUIZ, signIn, signInPage, uniqueName } from "../quiz/quiz-page.ts";

test("an instructor places a quiz from the home page; a student sees it and opens it", async ({ page, browser }) => {
  await signInPage(page, uniqueName("Ines"), "instructor");
  await page.goto("/");
  const form = page.getByRole("form", { name: "Place a quiz in this course" });
  const quiz = form.getByLabel("Quiz", { exact: true });
  await expect(quiz.locator(`option[value="${PAPER_QUIZ}"]`)).toHaveCount(1);
  await quiz.selectOption(PAPER_QUIZ);
  const title = uniqueName("Week 3 quiz");
  await form.getByLabel("Title students see (optional)").fill(title);
  await form.getByLabel("Due date (optional)").fill("2099-06-01T17:30");
  await form.getByRole("button", { name: "Place quiz" }).click();
  await expect(form.getByRole("status")).toHaveText(
    `Placed “${title}”. Students of the course now see it on their home page.`,
  );
  const placed = page.getByRole("list", { name: "Placed quizzes" }).getByRole("listitem").filter({ hasText: title });
  await expect(placed).toHaveCount(1);
  await expect(placed.getByRole("link", { name: "Settings" })).toBeVisible();

  const student = await signIn(browser, uniqueName("Sol"), "student");
  await student.page.goto("/");
  const row = student.page.getByRole("list", { name: "Quizzes" }).getByRole("listitem").filter({ hasText: title });
  await expect(row).toContainText("Not started");
  await expect(row).toContainText("due Jun 1, 2099");
  await row.getByRole("link", { name: `Start: ${title}` }).click();
  await expect(student.page).toHaveURL(/\/quiz\/[0-9a-f-]{36}$/);
  const placementId = new URL(student.page.url()).pathname.split("/")[2]!;
  const view = (await (await student.request.get(`/api/placements/${placementId}`)).json()) as {
    title: string;
    quiz: { id: string };
  };
  expect(view).toMatchObject({ title, quiz: { id: PAPER_QUIZ } });

  const ta = await signIn(browser, uniqueName("Tad"), "ta");
  await ta.page.goto("/");
  const staffRow = ta.page.getByRole("listitem").filter({ hasText: title });
  await expect(staffRow.getByRole("link", { name: "Grading" })).toHaveAttribute(
    "href",
    `/placements/${placementId}/grading`,
  );
  await expect(staffRow.getByRole("link", { name: "Settings" })).toHaveCount(0);
  await expect(ta.page.getByRole("form", { name: "Place a quiz in this course" })).toHaveCount(0);
  await student.context.close();
  await ta.context.close();
});
