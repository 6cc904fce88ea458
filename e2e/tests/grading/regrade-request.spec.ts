// A student's regrade request end to end: the student submits, staff score and release through the API, the
// student asks for a regrade of a released question on the results page, a TA answers it on the queue page with a
// new score (after stepping through the answer's saved versions), and the student reads the reply and the new score;
// the score history names the request's reason.
import { expect, test } from "../../fixtures.ts";
import {
  expectSaved,
  goToQuestion,
  myAttempt,
  openQuiz,
  paperPlacement,
  signIn,
  signInPage,
  uniqueName,
} from "../quiz/quiz-page.ts";

test("a student's regrade request is answered by a TA with a new score that the student then sees", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Rosa"), "student");
  const placementId = await paperPlacement(student.request);

  // A text answer in two saves, submitted in the player.
  const draft = "DVR composites the whole field;";
  const answer = `${draft} IR extracts one surface.`;
  await openQuiz(page, placementId);
  const qa = await goToQuestion(page, "Q1");
  await qa.getByLabel("Your answer").fill(draft);
  await expectSaved(page);
  await qa.getByLabel("Your answer").fill(answer);
  await expectSaved(page);
  await page.getByRole("button", { name: "Submit…" }).click();
  await page.getByRole("dialog").getByRole("button", { name: "Submit now" }).click();
  await expect(page.getByText("Submitted, waiting for grading")).toBeVisible();
  const { attempt } = await myAttempt(student.request, placementId);

  // The instructor scores Q1 (every other question is unanswered: 0 at submit) and releases the attempt.
  const instructor = await signIn(browser, uniqueName("Ida"), "instructor");
  const ta = await signIn(browser, uniqueName("Tariq"), "ta");
  try {
    const scored = await instructor.request.put(`/api/attempts/${attempt.id}/scores/q1`, {
      data: { points: 60, feedback: "Name a drawback of each." },
    });
    expect(scored.status()).toBe(200);
    expect((await instructor.request.post(`/api/attempts/${attempt.id}/release`)).status()).toBe(200);
    const before = (await (await ta.request.get(`/api/placements/${placementId}/regrade-requests`)).json()) as {
      counts: { open: number; escalated: number; resolved: number };
    };

    // The student asks on the results page.
    await page.reload();
    await expect(page.getByText("Score: 60 of 2100 points (3%)")).toBeVisible();
    const q1 = page.getByRole("article", { name: "Q1", exact: true });
    await q1.getByRole("button", { name: "Ask for a regrade of Q1…" }).click();
    const form = q1.getByRole("form", { name: "Ask for a regrade of Q1" });
    await form.getByRole("button", { name: "Send the request" }).click();
    await expect(form.getByRole("alert")).toHaveText("Write what you would like the course staff to look at again.");
    await form.getByLabel("Your message").fill("I named a drawback of each: cost for DVR, one surface for IR.");
    await form.getByRole("button", { name: "Send the request" }).click();
    const mine = q1.getByRole("region", { name: "Regrade requests for Q1" });
    await expect(mine.getByRole("heading", { level: 3 })).toHaveText(
      "Your regrade request: Waiting for an answer from the course staff",
    );
    await expect(q1.getByRole("button", { name: "Ask for a regrade of Q1…" })).toHaveCount(0);

    // The TA answers on the queue with a new score for the question.
    await ta.page.goto(`/placements/${placementId}/regrade-requests`);
    await expect(ta.page.getByTestId("request-counts")).toHaveText(
      `${before.counts.open + 1} open · ${before.counts.escalated} escalated · ${before.counts.resolved} resolved`,
    );
    const item = ta.page.getByRole("listitem", { name: `Q1 · ${student.name}, attempt 1` });
    await expect(item).toContainText("score now 60 of 100");
    await expect(item).toContainText("I named a drawback of each: cost for DVR, one surface for IR.");
    // How the student got there: two saves, stepped through with the keyboard.
    await item.getByRole("button", { name: "Show the saved versions" }).click();
    const versions = item.getByRole("region", { name: "Saved versions" });
    const slider = versions.getByRole("slider", { name: "Saved version" });
    await expect(versions.locator("output")).toHaveText(/^v2 of 2, \d\d:\d\d:\d\d, \+\d+ s \(submitted\)$/);
    await expect(versions.getByTestId("revision-changes")).toHaveText(
      `What this save changed: Text +${answer.length - draft.length} characters (${answer.length} in all)`,
    );
    await slider.focus();
    await slider.press("ArrowLeft");
    await expect(versions.locator("output")).toHaveText(/^v1 of 2, \d\d:\d\d:\d\d, first save$/);
    await expect(item.getByTestId("chosen-text")).toHaveText(draft);
    await expect(versions.locator("[data-rule]")).toHaveCount(0);
    const resolve = item.getByRole("form", { name: `Resolve the request on Q1, ${student.name}` });
    await resolve.getByLabel("Reply to the student").fill("Right, both drawbacks are there: 15 more points.");
    await resolve.getByRole("radio", { name: "New score for the question" }).check();
    await resolve.getByLabel("New points (0 to 100)").fill("75");
    await resolve.getByRole("button", { name: "Resolve" }).click();
    await expect(ta.page.getByText("Resolved the request on Q1.")).toBeVisible();
    await ta.page.getByRole("button", { name: /^Resolved \(/ }).click();
    await expect(item).toContainText("Score changed from 60 to 75 points");

    // The score history says why; the student sees the reply and the new score.
    const history = (await (await ta.request.get(`/api/attempts/${attempt.id}/questions/q1/history`)).json()) as {
      changes: { oldPoints: number | null; newPoints: number | null; reason: string; by: { displayName: string } }[];
    };
    expect(history.changes.at(-1)).toMatchObject({
      oldPoints: 60,
      newPoints: 75,
      reason: "regrade request: Right, both drawbacks are there: 15 more points.",
      by: { displayName: ta.name },
    });
    await page.reload();
    await expect(page.getByText("Score: 75 of 2100 points (4%)")).toBeVisible();
    await expect(page.locator('[data-question-points="q1"]')).toHaveText("75 / 100 points");
    await expect(mine.getByRole("heading", { level: 3 })).toHaveText("Your regrade request: Answered");
    await expect(mine).toContainText("Right, both drawbacks are there: 15 more points.");
    await expect(mine.getByTestId("regrade-outcome")).toHaveText("Score changed from 60 to 75 points.");
    expect((await myAttempt(student.request, placementId)).attempt.score).toBe(75);
  } finally {
    await instructor.context.close();
    await ta.context.close();
  }
});
