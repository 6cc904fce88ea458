// A student of the demo course takes the shipped paper quiz in the browser from start to
// submit, answering every kind of question (two parameter tasks by moving the real controls, one through the
// DVR/IR switch), and every answer is in Postgres exactly as given; choice questions are scored on the server at
// submit (checked against the YAML's keys); submit asks for confirmation and is idempotent; and the student's
// browser never receives a key, rubric or reference parameter.
import type { RenderParams } from "@volumevisual/quiz-schema";
import { expect, test } from "../../fixtures.ts";
import {
  answerOf,
  expectNoSecrets,
  expectSaved,
  goToQuestion,
  myAttempt,
  navItem,
  openGroup,
  openQuiz,
  paperPlacement,
  recordApiJson,
  sceneReady,
  secretFields,
  signInPage,
  uniqueName,
} from "./quiz-page.ts";

test.use({ viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 });

interface ReviewJson {
  scores: { questionId: string; status: string; points: number | null; source: string | null }[];
}

test("a student takes the paper quiz from start to submit; every answer is in Postgres as given", async ({
  page,
  request,
}) => {
  test.setTimeout(180_000);
  const student = await signInPage(page, uniqueName("Ada"), "student");
  const received = recordApiJson(page);
  const placementId = await paperPlacement(student.request);
  await openQuiz(page, placementId);
  const started = await myAttempt(student.request, placementId);
  expect(started.attempt.status).toBe("in_progress");
  expect(started.quiz.questions).toHaveLength(21);
  const initialOf = (id: string) =>
    (started.quiz.questions.find((q) => q.id === id)?.scene as { initial: RenderParams }).initial;
  await expect(navItem(page, "Q1")).toHaveAccessibleName("Q1, not answered");

  // Text (Q1).
  let qa = await goToQuestion(page, "Q1");
  const essay = "DVR shows the whole field but costs more per frame; IR shows one crisp surface, fast once extracted.";
  await qa.getByLabel("Your answer").fill(essay);
  await expect(navItem(page, "Q1")).toHaveAccessibleName("Q1, answered");

  // Single choice, right (Q2: 128 × √3) and wrong (Q7: the key is "Isosurface extraction").
  qa = await goToQuestion(page, "Q2");
  await qa.getByRole("radio", { name: "About 222 (128 × √3)" }).check();
  qa = await goToQuestion(page, "Q7");
  await qa.getByRole("radio", { name: /^Compositing the samples/ }).check();
  await expect(navItem(page, "Q7")).toHaveAccessibleName("Q7, answered");

  // Multiple choice, the key's set (Q3), and two of the three right options with a wrong one (Q5, right minus
  // wrong: 2/3 - 1/3 of the points).
  qa = await goToQuestion(page, "Q3");
  for (const name of [/^Increasing the sampling rate/, /^Rendering a larger image/, /^Turning lighting on/])
    await qa.getByRole("checkbox", { name }).check();
  qa = await goToQuestion(page, "Q5");
  for (const name of ["Early ray termination", "Empty space skipping", "Marching cubes"])
    await qa.getByRole("checkbox", { name }).check();
  await expectSaved(page);

  // A parameter task by its controls (Q10, Fuel: lighting and sampling rate only). Opening it is not an answer.
  qa = await goToQuestion(page, "Q10");
  await sceneReady(page, "q10");
  await expect(navItem(page, "Q10")).toHaveAccessibleName("Q10, not answered");
  await expect(page.getByRole("slider", { name: "X min", exact: true })).toBeDisabled();
  await openGroup(page, "Lighting Parameters");
  await page.getByRole("slider", { name: "Ambient", exact: true }).fill("0.6");
  await openGroup(page, "Volume Rendering");
  const rate = page.getByRole("slider", { name: "Sampling Rate", exact: true });
  await rate.focus();
  for (let i = 0; i < 3; i++) await rate.press("PageUp");
  const rateText = (await rate.getAttribute("aria-valuetext")) ?? "";
  const samplingRate = Number(rateText.split(":")[0]);
  expect(samplingRate).toBeGreaterThan(initialOf("q10").samplingRate);
  await expect(navItem(page, "Q10")).toHaveAccessibleName("Q10, answered");
  await expect(qa).toContainText("Your latest settings are saved.");

  // A parameter task with the DVR/IR switch (Q18, Buckyball): cut the cage open while looking at the isosurface.
  qa = await goToQuestion(page, "Q18");
  await sceneReady(page, "q18");
  await page.getByRole("radio", { name: "IR" }).check();
  await expect(page.getByRole("region", { name: "Isosurface rendering", exact: true })).toBeVisible();
  // The isosurface is extracted and drawn (the workspace settles only then).
  await expect(page.locator(".vv-quiz-scene")).toHaveAttribute("data-status", "ready", { timeout: 60_000 });
  await openGroup(page, "Cutting Plane");
  const zMin = page.getByRole("slider", { name: "Z min", exact: true });
  const zMax = page.getByRole("slider", { name: "Z max", exact: true });
  await zMin.fill("0.38");
  await zMax.fill("0.62");
  await expect(zMax).toHaveAttribute("aria-valuetext", /^62%/);
  await page.getByRole("radio", { name: "DVR" }).check();
  await expect(page.getByRole("region", { name: "Direct volume rendering", exact: true })).toBeVisible();
  await expect(navItem(page, "Q18")).toHaveAccessibleName("Q18, answered");
  await expect(qa).toContainText("Your latest settings are saved.");
  await expectSaved(page);

  // Postgres has each answer exactly as given, the parameter tasks as whole RenderParams snapshots.
  const saved = await myAttempt(student.request, placementId);
  expect(answerOf(saved, "q1")?.value).toEqual({ kind: "text", text: essay });
  expect(answerOf(saved, "q2")?.value).toEqual({ kind: "single-choice", optionId: "c" });
  expect(answerOf(saved, "q7")?.value).toEqual({ kind: "single-choice", optionId: "compositing" });
  expect(answerOf(saved, "q3")?.value).toEqual({
    kind: "multiple-choice",
    optionIds: ["sampling", "image-size", "lighting"],
  });
  expect(answerOf(saved, "q5")?.value).toEqual({
    kind: "multiple-choice",
    optionIds: ["early-termination", "empty-space", "marching-cubes"],
  });
  const q10 = initialOf("q10");
  expect(answerOf(saved, "q10")?.value).toEqual({
    kind: "parameter-task",
    params: { ...q10, samplingRate, lighting: { ...q10.lighting, ambient: 0.6 } },
  });
  const q18 = initialOf("q18");
  expect(answerOf(saved, "q18")?.value).toEqual({
    kind: "parameter-task",
    params: { ...q18, cutting: { ...q18.cutting, z: [0.38, 0.62] } },
  });
  expect(saved.answers.map((a) => a.questionId).sort()).toEqual(["q1", "q10", "q18", "q2", "q3", "q5", "q7"]);

  // Submit: the dialog lists what is unanswered and offers a way back; "Keep working" changes nothing.
  await page.getByRole("button", { name: "Submit…" }).click();
  const dialog = page.getByRole("dialog", { name: "Submit your attempt?" });
  await expect(dialog).toContainText("14 questions are not answered yet");
  const missing = dialog.getByRole("list", { name: "Questions not answered" });
  await expect(missing.getByRole("button", { name: "Q4", exact: true })).toBeVisible();
  await expect(missing.getByRole("button", { name: "Q2", exact: true })).toHaveCount(0);
  await dialog.getByRole("button", { name: "Keep working" }).click();
  await expect(dialog).toHaveCount(0);
  expect((await myAttempt(student.request, placementId)).attempt.status).toBe("in_progress");
  await page.getByRole("button", { name: "Submit…" }).click();
  const submitted = page.waitForResponse((r) => r.url().endsWith("/submit") && r.request().method() === "POST");
  await dialog.getByRole("button", { name: "Submit now" }).click();
  expect((await submitted).status()).toBe(200);
  await expect(page.getByText("Submitted, waiting for grading")).toBeVisible();

  const after = await myAttempt(student.request, placementId);
  expect(after.attempt).toMatchObject({ status: "submitted", submitReason: "student", score: null, releasedAt: null });
  expect(after.results).toBeNull();
  expect(after.answers).toEqual(saved.answers);
  // Submitting again is harmless: same attempt, same time, same answers; a late save is refused.
  const again = await student.request.post(`/api/attempts/${after.attempt.id}/submit`);
  expect(again.status()).toBe(200);
  expect(await again.json()).toMatchObject({ id: after.attempt.id, status: "submitted", submitReason: "student" });
  const late = await student.request.put(`/api/attempts/${after.attempt.id}/answers/q4`, {
    data: { version: 1, value: { kind: "text", text: "too late" } },
  });
  expect(late.status()).toBe(409);
  const final = await myAttempt(student.request, placementId);
  expect(final.attempt).toEqual(after.attempt);
  expect(final.answers).toEqual(saved.answers);

  // Scored on the server at submit, as the YAML's keys imply; text answers wait for a person, parameter answers go
  // to the automatic grader (tests/grading follows one to its score).
  expect(
    (await request.post("/api/dev/sign-in", { data: { name: uniqueName("Ines"), role: "instructor" } })).ok(),
  ).toBe(true);
  const review = (await (await request.get(`/api/attempts/${after.attempt.id}/review`)).json()) as ReviewJson;
  const score = (id: string) => review.scores.find((s) => s.questionId === id);
  expect(score("q2")).toMatchObject({ status: "graded", points: 100, source: "auto" });
  expect(score("q3")).toMatchObject({ status: "graded", points: 100, source: "auto" });
  expect(score("q7")).toMatchObject({ status: "graded", points: 0, source: "auto" });
  expect(score("q5")).toMatchObject({ status: "graded", points: 33.333, source: "auto" });
  expect(score("q1")).toMatchObject({ status: "pending", points: null });
  expect(["pending", "graded"]).toContain(score("q10")?.status);
  expect([null, "grader"]).toContain(score("q10")?.source);
  expect(score("q4")).toMatchObject({ status: "graded", points: 0 });

  // The student's browser got no key, rubric or reference parameter; the staff reply has them (the check works).
  expect(secretFields(review).length).toBeGreaterThan(0);
  expect(await expectNoSecrets(received)).toBeGreaterThan(5);
});
