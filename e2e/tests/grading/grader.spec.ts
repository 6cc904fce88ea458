// The grading service end to end: a student, told beforehand what will be graded, answers a parameter task with
// the real controls and submits in the browser; the server's own grading worker re-renders the answer, and within a
// minute the instructor sees, on the attempt, the grader's points per criterion with a sentence each and the three
// images (the student's render, the reference, their difference) at their own size.
import { expect, test } from "../../fixtures.ts";
import {
  goToQuestion,
  myAttempt,
  navItem,
  openGroup,
  openQuiz,
  paperPlacement,
  sceneReady,
  signIn,
  signInPage,
  uniqueName,
} from "../quiz/quiz-page.ts";

test.use({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 0.5 });

test("a submitted parameter answer is graded within a minute, per criterion, with three images", async ({
  page,
  browser,
}) => {
  test.setTimeout(240_000);
  const student = await signInPage(page, uniqueName("Gia"), "student");
  const placementId = await paperPlacement(student.request);
  await openQuiz(page, placementId);

  // Q10 (Fuel): lighting on, strong diffuse light and highlights, more samples, as the reference image suggests.
  const qa = await goToQuestion(page, "Q10");
  await sceneReady(page, "q10");
  const aspects = qa.getByRole("region", { name: "What will be graded" });
  await expect(aspects.getByRole("listitem")).toHaveCount(7);
  await expect(aspects).toContainText("Lighting is on (20 points)");
  await expect(aspects).not.toContainText("0.35"); // labels, not thresholds
  await openGroup(page, "Lighting Parameters");
  await page.getByRole("switch", { name: "Lighting", exact: true }).check();
  await page.getByRole("slider", { name: "Ambient", exact: true }).fill("0.2");
  await page.getByRole("slider", { name: "Diffuse", exact: true }).fill("0.9");
  await page.getByRole("slider", { name: "Specular", exact: true }).fill("0.7");
  await openGroup(page, "Volume Rendering");
  const rate = page.getByRole("slider", { name: "Sampling Rate", exact: true });
  await rate.focus();
  for (let i = 0; i < 6; i++) await rate.press("PageUp");
  await expect(navItem(page, "Q10")).toHaveAccessibleName("Q10, answered");
  await expect(qa).toContainText("Your latest settings are saved.");

  await page.getByRole("button", { name: "Submit…" }).click();
  await page.getByRole("dialog").getByRole("button", { name: "Submit now" }).click();
  await expect(page.getByText("Submitted, waiting for grading")).toBeVisible();
  const submittedAt = Date.now();
  const { attempt } = await myAttempt(student.request, placementId);

  const instructor = await signIn(browser, uniqueName("Ines"), "instructor");
  await instructor.page.goto(`/placements/${placementId}/settings`);
  const attempts = instructor.page.getByRole("region", { name: "Attempts", exact: true });
  await attempts.getByRole("button", { name: `Grade ${student.name}'s attempt 1` }).click();
  const q10 = instructor.page.locator('article[data-question="q10"]');
  await expect(q10.locator("[data-grader-state]")).toHaveAttribute("data-grader-state", "graded", {
    timeout: 60_000,
  });
  const seenAfter = (Date.now() - submittedAt) / 1000;
  console.log(`[grading e2e] the instructor saw the grader's scores ${seenAfter.toFixed(1)} s after the submit`);
  expect(seenAfter).toBeLessThan(60);

  // The three images, decoded, at the grader's size and shown at it.
  for (const name of [/^The student's rendering/, /^The reference/, /^Difference image/]) {
    const img = q10.getByRole("img", { name });
    await img.scrollIntoViewIfNeeded();
    await expect(img).toBeVisible();
    await expect
      .poll(() =>
        img.evaluate((e: HTMLImageElement) => [
          e.complete,
          e.naturalWidth,
          Math.round(e.getBoundingClientRect().width),
        ]),
      )
      .toEqual([true, 256, 256]);
  }
  // Per criterion: the grader's points prefilled and its sentence; they add up to the question's score.
  const form = instructor.page.getByRole("form", { name: "Score for Q10", exact: true });
  const lighting = form.getByRole("spinbutton", { name: "Q10, Lighting is on: points of 20" });
  await expect(lighting).toHaveValue("20");
  await expect(form).toContainText("Lighting is on, with diffuse light 0.9; full points need lighting on.");
  await expect(form).toContainText(/similarity of \d\.\d\d to the reference/);
  const review = (await (await instructor.request.get(`/api/attempts/${attempt.id}/review`)).json()) as {
    scores: { questionId: string; source: string; points: number; criteria: { points: number }[] }[];
  };
  const score = review.scores.find((s) => s.questionId === "q10")!;
  expect(score.source).toBe("grader");
  expect(score.criteria).toHaveLength(7);
  expect(score.criteria.reduce((n, c) => n + c.points, 0)).toBeCloseTo(score.points, 6);
  expect(score.points).toBeGreaterThanOrEqual(60);
  await instructor.context.close();
});
