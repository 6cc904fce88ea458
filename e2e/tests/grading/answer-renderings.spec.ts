// Answer renderings are sharp where staff and students read them: a parameter answer the grader has no images of
// yet is rendered by the server beside the reference image, on the instructor's attempt view and on the student's
// results page, each with at least as many pixels as it covers on a 2x screen (never a small image stretched
// across the column). apps/web/src/quiz/results/sharp-size.ts decides the sizes.
import type { Locator } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { paperPlacement, signIn, signInPage, uniqueName } from "../quiz/quiz-page.ts";

test.use({ viewport: { width: 1366, height: 900 }, deviceScaleFactor: 2 });

/** The image's own pixels against the device pixels it covers, once it has loaded. */
async function expectSharp(img: Locator): Promise<void> {
  await img.scrollIntoViewIfNeeded();
  await expect
    .poll(() => img.evaluate((e: HTMLImageElement) => e.complete && e.naturalWidth > 0), { timeout: 30_000 })
    .toBe(true);
  const { natural, shown, ratio } = await img.evaluate((e: HTMLImageElement) => ({
    natural: e.naturalWidth,
    shown: e.getBoundingClientRect().width,
    ratio: window.devicePixelRatio,
  }));
  expect(ratio).toBe(2);
  // A real picture, not a thumbnail: the old page showed 256 pixels stretched over about 450 CSS pixels here.
  expect(shown).toBeGreaterThan(200);
  expect(natural, `${natural} pixels shown over ${shown} CSS pixels at 2x`).toBeGreaterThanOrEqual(shown * ratio);
}

test("an ungraded parameter answer and its reference are sharp for the instructor and on the results page", async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const student = await signInPage(page, uniqueName("Sharp"), "student");
  const placementId = await paperPlacement(student.request);
  const started = await student.request.post(`/api/placements/${placementId}/attempts`);
  expect([200, 201]).toContain(started.status());
  const view = (await started.json()) as {
    attempt: { id: string };
    quiz: { questions: { id: string; scene?: { initial: unknown } }[] };
  };
  const attemptId = view.attempt.id;
  // Q10 (Fuel, DVR, with a reference image): its starting settings, saved as the answer.
  const params = view.quiz.questions.find((q) => q.id === "q10")!.scene!.initial;
  const saved = await student.request.put(`/api/attempts/${attemptId}/answers/q10`, {
    data: { version: 1, value: { kind: "parameter-task", params } },
  });
  expect(saved.status()).toBe(200);

  // The instructor views the running attempt: the server renders the saved parameters (the grader has none yet).
  const instructor = await signIn(browser, uniqueName("Ines"), "instructor", { deviceScaleFactor: 2 });
  await instructor.page.goto(`/placements/${placementId}/settings`);
  const attempts = instructor.page.getByRole("region", { name: "Attempts", exact: true });
  await attempts.getByRole("button", { name: `View ${student.name}'s attempt 1` }).click();
  const q10 = instructor.page.locator('article[data-question="q10"]');
  await expectSharp(q10.getByRole("img", { name: "The student's rendering" }));
  await expectSharp(q10.getByRole("img", { name: "The reference image" }));
  await instructor.context.close();

  // Submitted, not released: the results page shows the answer as saved, rendered by the server.
  expect((await student.request.post(`/api/attempts/${attemptId}/submit`)).status()).toBe(200);
  await page.goto(`/quiz/${placementId}`);
  const review = page.locator('article[data-question="q10"]');
  await expectSharp(review.getByRole("img", { name: /^Your rendering/ }));
  await expectSharp(review.getByRole("img", { name: "The reference image" }));
});
