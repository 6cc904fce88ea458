// A student launched from the LMS takes the quiz and submits; the LMS learns at once that the work waits for a
// grader (PendingManual); the instructor, launched from the same LMS, grades the text answer and releases; the
// score arrives in the LMS's gradebook, sent from the outbox with a token the LMS issued for the tool's signed
// client assertion.
//
// The quiz is answered through the API from the student's launched page (the session the launch made), the same
// calls the quiz player makes (the player's own UI is covered by e2e/tests/quiz/).
import { expect, test } from "../../fixtures.ts";
import { type Classroom, classroom, pageApi, quizLink, until } from "./lms.ts";

let c: Classroom;
test.afterEach(async () => {
  await c?.lms.close();
});

test("a student's launch, submit and released score arrive in the LMS gradebook", async ({
  page,
  browser,
  baseURL,
}) => {
  c = await classroom(baseURL!);
  const link = quizLink(c, baseURL!);

  await page.goto(c.lms.launchUrl({ userId: c.student.id, courseId: c.course.id, linkId: link.id, mode: "window" }));
  await expect(page).toHaveURL(/\/quiz\/[0-9a-f-]{36}$/);
  const placementId = new URL(page.url()).pathname.split("/")[2]!;
  const started = await pageApi<{ attempt: { id: string } }>(page, "POST", `/api/placements/${placementId}/attempts`);
  expect([200, 201]).toContain(started.status);
  const attemptId = started.body.attempt.id;
  const save = (q: string, value: unknown) =>
    pageApi(page, "PUT", `/api/attempts/${attemptId}/answers/${q}`, { version: 10, value });
  expect((await save("q2", { kind: "single-choice", optionId: "c" })).status).toBe(200);
  expect((await save("q1", { kind: "text", text: "Transparent voxels let the inner structures show." })).status).toBe(
    200,
  );
  expect((await pageApi(page, "POST", `/api/attempts/${attemptId}/submit`)).status).toBe(200);

  const lineItem = link.lineItemId!;
  const pending = await until("the submission in the LMS", () => c.lms.model.grade(lineItem, c.student.id));
  expect(pending).toMatchObject({ activityProgress: "Submitted", gradingProgress: "PendingManual" });
  expect(pending.scoreGiven).toBeUndefined();

  const teacher = await (await browser.newContext()).newPage();
  await teacher.goto(c.lms.launchUrl({ userId: c.teacher.id, courseId: c.course.id, linkId: link.id, mode: "window" }));
  await expect(teacher).toHaveURL(new RegExp(`/placements/${placementId}/settings$`));
  expect((await pageApi(teacher, "PUT", `/api/attempts/${attemptId}/scores/q1`, { points: 4 })).status).toBe(200);
  const released = await pageApi<{ released: string[] }>(teacher, "POST", `/api/placements/${placementId}/release`, {
    attemptIds: [attemptId],
  });
  expect(released.body.released).toEqual([attemptId]);

  const graded = await until("the released score in the LMS", () => {
    const g = c.lms.model.grade(lineItem, c.student.id);
    return g?.gradingProgress === "FullyGraded" ? g : null;
  });
  // Exactly the quiz's score: q2 answered with its key (c, 100 points), q1 given 4 by the instructor, the other 19
  // questions unanswered; out of the quiz's 21 questions of 100 points each (quizzes/volumevisual-paper.yaml).
  expect(graded).toMatchObject({ activityProgress: "Completed", scoreGiven: 104, scoreMaximum: 2100 });
  expect(c.lms.model.errors).toEqual([]);

  const deliveries = await pageApi<{
    students: { student: { displayName: string }; state: string; history: { outcome: string }[] }[];
  }>(teacher, "GET", `/api/placements/${placementId}/grade-deliveries`);
  expect(deliveries.body.students).toEqual([
    expect.objectContaining({
      student: expect.objectContaining({ displayName: "Stan Student" }),
      state: "delivered",
    }),
  ]);

  // The student sees the grade where students look for it: the LMS's course page.
  await page.goto(c.lms.coursePageUrl(c.course.id, c.student.id, "window"));
  await expect(page.locator(`[data-grade="${link.id}"]`)).toContainText("104 / 2100 (FullyGraded)");
  await teacher.context().close();
});
