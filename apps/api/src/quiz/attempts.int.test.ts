// Attempts end to end through the HTTP API on a real Postgres: start and resume, versioned saves (idempotent, never
// overwritten by a stale write, even under concurrency), submit (idempotent, racing saves), choice scoring at
// submit, staff scoring, release, and the rows left for the grader and the LMS.
import type {
  AttemptView,
  QuestionScore,
  SavedAnswer,
  StaffAttemptView,
  StudentParameterTask,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "attempts");
  // The TAs of this course may release (dashboard/release.ts; only instructors may by default).
  await server.ctx.db().course.update({ where: { id: course.courseId }, data: { taCanRelease: true } });
});
afterAll(async () => {
  await server?.close();
});

const save = (c: Client, attemptId: string, questionId: string, version: number, value: unknown) =>
  c.call<SavedAnswer>("PUT", `/api/attempts/${attemptId}/answers/${questionId}`, { version, value });

async function startAttempt(student: Client): Promise<AttemptView> {
  const res = await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
  expect([200, 201]).toContain(res.status);
  return res.body;
}

describe("starting and resuming", () => {
  it("starts once, then resumes the same attempt (a second device, a double click)", async () => {
    const ada = await course.member("Ada", "student");
    const first = await ada.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
    expect(first.status).toBe(201);
    expect(first.body.attempt).toMatchObject({ number: 1, status: "in_progress", score: null, maxScore: 2100 });
    expect(first.body.quiz.questions).toHaveLength(21);
    const [again, parallel] = await Promise.all([
      ada.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`),
      ada.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`),
    ]);
    expect(again.status).toBe(200);
    expect(parallel.status).toBe(200);
    expect(again.body.attempt.id).toBe(first.body.attempt.id);
    expect(parallel.body.attempt.id).toBe(first.body.attempt.id);
  });

  it("resumes with every saved answer, from another session of the same student", async () => {
    const bo = await course.member("Bo", "student");
    const { attempt } = await startAttempt(bo);
    expect((await save(bo, attempt.id, "q1", 1, { kind: "text", text: "DVR shows everything" })).status).toBe(200);
    expect((await save(bo, attempt.id, "q2", 3, { kind: "single-choice", optionId: "c" })).status).toBe(200);
    const otherDevice = await course.member("Bo", "student"); // same user, a new session
    const view = await otherDevice.call<AttemptView>("GET", `/api/attempts/${attempt.id}`);
    expect(view.status).toBe(200);
    expect(view.body.answers.map((a) => [a.questionId, a.version, a.value])).toEqual([
      ["q1", 1, { kind: "text", text: "DVR shows everything" }],
      ["q2", 3, { kind: "single-choice", optionId: "c" }],
    ]);
    expect(Date.parse(view.body.serverTime)).toBeGreaterThan(Date.parse(attempt.startedAt));
  });
});

describe("saving answers", () => {
  let student: Client;
  let view: AttemptView;
  beforeAll(async () => {
    student = await course.member("Cy", "student");
    view = await startAttempt(student);
  });

  it("keeps the highest version: a stale write never overwrites a newer one", async () => {
    const id = view.attempt.id;
    expect((await save(student, id, "q1", 5, { kind: "text", text: "five" })).status).toBe(200);
    const stale = await save(student, id, "q1", 4, { kind: "text", text: "four" });
    expect(stale.status).toBe(409);
    expect(stale.body).toMatchObject({ error: { code: "stale_version" } });
    const conflict = await save(student, id, "q1", 5, { kind: "text", text: "other five" });
    expect(conflict.status).toBe(409);
    expect(conflict.body).toMatchObject({ error: { code: "version_conflict" } });
    const retry = await save(student, id, "q1", 5, { kind: "text", text: "five" });
    expect(retry.status).toBe(200);
    expect(retry.body.version).toBe(5);
    const answers = (await student.call<AttemptView>("GET", `/api/attempts/${id}`)).body.answers;
    expect(answers.find((a) => a.questionId === "q1")).toMatchObject({ version: 5, value: { text: "five" } });
  });

  it("keeps the newest of many concurrent saves, whatever order they arrive in", async () => {
    const id = view.attempt.id;
    const versions = Array.from({ length: 40 }, (_, i) => i + 1).sort(() => Math.random() - 0.5);
    const replies = await Promise.all(
      versions.map((v) => save(student, id, "q17", v, { kind: "text", text: `version ${v}` })),
    );
    for (const r of replies) expect([200, 409]).toContain(r.status);
    const acked = replies.filter((r) => r.status === 200).map((r) => r.body.version);
    expect(acked).toContain(40);
    const stored = (await student.call<AttemptView>("GET", `/api/attempts/${id}`)).body.answers.find(
      (a) => a.questionId === "q17",
    );
    expect(stored).toMatchObject({ version: 40, value: { kind: "text", text: "version 40" } });
  });

  it("refuses answers that do not fit the question, with a 400 that says why", async () => {
    const id = view.attempt.id;
    const wrongKind = await save(student, id, "q2", 1, { kind: "text", text: "c" });
    expect(wrongKind.status).toBe(400);
    expect(wrongKind.body).toMatchObject({
      error: { code: "answer_mismatch", message: "question q2 is single-choice, not text" },
    });
    const badOption = await save(student, id, "q3", 1, { kind: "multiple-choice", optionIds: ["nope"] });
    expect(badOption.status).toBe(400);
    const malformed = await save(student, id, "q2", 0, { kind: "single-choice", optionId: "c" });
    expect(malformed.status).toBe(400);
    expect(malformed.body).toMatchObject({ error: { code: "invalid_request" } });
    expect((await save(student, id, "q99", 1, { kind: "text", text: "" })).status).toBe(404);
  });

  it("stores a parameter task's full RenderParams, and refuses changes to controls the question disables", async () => {
    const id = view.attempt.id;
    const q10 = view.quiz.questions.find((q) => q.id === "q10") as StudentParameterTask;
    const params = structuredClone(q10.scene.initial);
    params.samplingRate = 3;
    params.lighting = { ...params.lighting, enabled: true, diffuse: 0.9 };
    expect((await save(student, id, "q10", 1, { kind: "parameter-task", params })).status).toBe(200);
    const stored = (await student.call<AttemptView>("GET", `/api/attempts/${id}`)).body.answers.find(
      (a) => a.questionId === "q10",
    );
    expect(stored?.value).toEqual({ kind: "parameter-task", params });
    const changedTf = structuredClone(params);
    changedTf.transferFunction.opacityNodes[1]!.opacity = 0.9;
    const refused = await save(student, id, "q10", 2, { kind: "parameter-task", params: changedTf });
    expect(refused.status).toBe(400);
    expect(refused.body).toMatchObject({
      error: { message: "these controls are not enabled in question q10: transferFunction" },
    });
    const otherData = await save(student, id, "q10", 3, {
      kind: "parameter-task",
      params: { ...params, dataset: { id: "bonsai" } },
    });
    expect(otherData.status).toBe(400);
  });
});

describe("submitting", () => {
  it("scores choice questions at once, leaves text and parameter answers for grading, and is idempotent", async () => {
    const dee = await course.member("Dee", "student");
    const { attempt, quiz } = await startAttempt(dee);
    const id = attempt.id;
    const q6 = quiz.questions.find((q) => q.id === "q6") as StudentParameterTask;
    await save(dee, id, "q2", 1, { kind: "single-choice", optionId: "c" }); // right: 100
    await save(dee, id, "q7", 1, { kind: "single-choice", optionId: "sampling" }); // wrong: 0
    await save(dee, id, "q3", 1, { kind: "multiple-choice", optionIds: ["sampling", "image-size"] }); // 2/3
    await save(dee, id, "q5", 1, { kind: "multiple-choice", optionIds: ["early-termination", "marching-cubes"] }); // 1/3 - 1/3
    await save(dee, id, "q1", 1, { kind: "text", text: "DVR: everything at once; IR: crisp and fast." });
    await save(dee, id, "q6", 1, { kind: "parameter-task", params: q6.scene.initial });

    const [a, b] = await Promise.all([
      dee.call<AttemptView["attempt"]>("POST", `/api/attempts/${id}/submit`),
      dee.call<AttemptView["attempt"]>("POST", `/api/attempts/${id}/submit`),
    ]);
    expect(a.status).toBe(200);
    expect(b.status).toBe(200);
    expect(a.body).toMatchObject({
      status: "submitted",
      submitReason: "student",
      gradingState: "pending",
      score: null,
    });
    expect(b.body.submittedAt).toBe(a.body.submittedAt);
    const again = await dee.call<AttemptView["attempt"]>("POST", `/api/attempts/${id}/submit`);
    expect(again.body.submittedAt).toBe(a.body.submittedAt);

    const late = await save(dee, id, "q2", 2, { kind: "single-choice", optionId: "a" });
    expect(late.status).toBe(409);
    expect(late.body).toMatchObject({ error: { code: "attempt_closed" } });

    const db = server.ctx.db();
    const scores = new Map(
      (await db.questionScore.findMany({ where: { attemptId: id } })).map((s) => [s.questionId, s]),
    );
    expect(scores.size).toBe(21);
    expect(scores.get("q2")).toMatchObject({ status: "graded", points: 100, source: "auto" });
    expect(scores.get("q7")).toMatchObject({ status: "graded", points: 0 });
    expect(scores.get("q3")).toMatchObject({ status: "graded", points: 66.667 });
    expect(scores.get("q5")).toMatchObject({ status: "graded", points: 0 });
    expect(scores.get("q1")).toMatchObject({ status: "pending", points: null });
    expect(scores.get("q6")).toMatchObject({ status: "pending", points: null, answerVersion: 1 });
    expect(scores.get("q4")).toMatchObject({ status: "graded", points: 0, feedback: "No answer was saved." });
    expect(
      await db.gradingJob.findMany({ where: { attemptId: id }, select: { questionId: true, status: true } }),
    ).toEqual([{ questionId: "q6", status: "queued" }]);
    const outbox = await db.gradeOutbox.findMany({ where: { attemptId: id } });
    expect(outbox).toHaveLength(1);
    expect(outbox[0]).toMatchObject({
      activityProgress: "Submitted",
      gradingProgress: "PendingManual",
      scoreGiven: null,
    });
  });

  it("never loses a save acknowledged before a racing submit, and refuses every save after it", async () => {
    const eve = await course.member("Eve", "student");
    const { attempt } = await startAttempt(eve);
    const id = attempt.id;
    const saves = Array.from({ length: 30 }, (_, i) =>
      save(eve, id, "q21", i + 1, { kind: "text", text: `v${i + 1}` }),
    );
    const submit = eve.call("POST", `/api/attempts/${id}/submit`);
    const replies = await Promise.all(saves);
    expect((await submit).status).toBe(200);
    const acked = replies.filter((r) => r.status === 200).map((r) => r.body.version);
    for (const r of replies) if (r.status !== 200) expect([409]).toContain(r.status);
    const stored = await server.ctx.db().answer.findUnique({
      where: { attemptId_questionId: { attemptId: id, questionId: "q21" } },
    });
    if (acked.length > 0) expect(stored?.version).toBeGreaterThanOrEqual(Math.max(...acked));
    const score = await server.ctx.db().questionScore.findUnique({
      where: { attemptId_questionId: { attemptId: id, questionId: "q21" } },
    });
    expect(score?.answerVersion ?? null).toBe(stored?.version ?? null);
  });
});

describe("grading and release", () => {
  it("lets staff score by hand, shows students nothing until release, then scores and feedback per question", async () => {
    const fay = await course.member("Fay", "student");
    const ta = await course.member("Tam", "ta");
    const { attempt, quiz } = await startAttempt(fay);
    const id = attempt.id;
    const q18 = quiz.questions.find((q) => q.id === "q18") as StudentParameterTask;
    await save(fay, id, "q2", 1, { kind: "single-choice", optionId: "c" });
    await save(fay, id, "q11", 1, { kind: "text", text: "More samples per ray, so no wood-grain artifacts." });
    await save(fay, id, "q18", 1, { kind: "parameter-task", params: q18.scene.initial });
    await fay.call("POST", `/api/attempts/${id}/submit`);

    const early = await ta.call("POST", `/api/attempts/${id}/release`);
    expect(early.body).toMatchObject({
      released: [],
      notReleased: [{ attemptId: id, reason: "2 question(s) wait for grading" }],
    });

    const text = await ta.call<QuestionScore>("PUT", `/api/attempts/${id}/scores/q11`, {
      points: 90,
      feedback: "Good.",
    });
    expect(text.status).toBe(200);
    expect(text.body).toMatchObject({
      status: "graded",
      points: 90,
      source: "staff",
      gradedBy: { displayName: "Tam" },
    });
    const tooMany = await ta.call("PUT", `/api/attempts/${id}/scores/q18`, {
      criteria: [{ id: "cutting", points: 31 }],
    });
    expect(tooMany.status).toBe(400);
    const byCriteria = await ta.call<QuestionScore>("PUT", `/api/attempts/${id}/scores/q18`, {
      criteria: [
        { id: "cutting", points: 0, comment: "No cut: the hollow center is not visible." },
        { id: "color", points: 10 },
        { id: "lighting", points: 0 },
        { id: "distance", points: 0, comment: "Too far away." },
      ],
      feedback: "Use the Z cutting planes.",
    });
    expect(byCriteria.status).toBe(200);
    expect(byCriteria.body.points).toBe(10);
    expect(byCriteria.body.criteria.map((c) => [c.id, c.points, c.maxPoints])).toEqual([
      ["cutting", 0, 30],
      ["color", 10, 30],
      ["lighting", 0, 20],
      ["distance", 0, 20],
    ]);

    const before = await fay.call<AttemptView>("GET", `/api/attempts/${id}`);
    expect(before.body.results).toBeNull();
    expect(before.body.attempt).toMatchObject({ gradingState: "graded", score: null });
    const review = await ta.call<StaffAttemptView>("GET", `/api/attempts/${id}/review`);
    expect(review.body.attempt.score).toBe(200); // q2 100 + q11 90 + q18 10, all else 0

    const release = await ta.call("POST", `/api/placements/${course.placementId}/release`, { attemptIds: [id] });
    expect(release.body).toMatchObject({ released: [id], notReleased: [] });
    const after = await fay.call<AttemptView>("GET", `/api/attempts/${id}`);
    expect(after.body.attempt.score).toBe(200);
    expect(after.body.results?.score).toBe(200);
    const byQuestion = new Map(after.body.results?.questions.map((q) => [q.questionId, q]));
    expect(byQuestion.get("q2")).toMatchObject({ points: 100, maxPoints: 100 });
    // Fay has an attempt left, so the key stays hidden (quiz/reveal.int.test.ts shows when it appears).
    expect(byQuestion.get("q2")).not.toHaveProperty("correctOptionIds");
    expect(byQuestion.get("q11")).toMatchObject({ points: 90, feedback: "Good." });
    expect(byQuestion.get("q18")?.criteria[0]).toMatchObject({
      id: "cutting",
      comment: "No cut: the hollow center is not visible.",
    });

    // A change after release is reported to the LMS again; release itself was reported once.
    await ta.call("PUT", `/api/attempts/${id}/scores/q11`, { points: 95, feedback: "Very good." });
    const outbox = await server.ctx
      .db()
      .gradeOutbox.findMany({ where: { attemptId: id }, orderBy: { createdAt: "asc" } });
    expect(outbox.map((o) => [o.gradingProgress, o.scoreGiven])).toEqual([
      ["PendingManual", null],
      ["FullyGraded", 200],
      ["FullyGraded", 205],
    ]);
  });

  it("counts attempts: a student with no attempts left is told so, an extra attempt lets them start", async () => {
    const gus = await course.member("Gus", "student");
    for (let i = 0; i < 2; i++) {
      const { attempt } = await startAttempt(gus);
      await gus.call("POST", `/api/attempts/${attempt.id}/submit`);
    }
    const third = await gus.call("POST", `/api/placements/${course.placementId}/attempts`);
    expect(third.status).toBe(409);
    expect(third.body).toMatchObject({ error: { code: "no_attempts_left" } });
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/accommodations/${gus.userId}`, {
      extraAttempts: 1,
    });
    const granted = await gus.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
    expect(granted.status).toBe(201);
    expect(granted.body.attempt.number).toBe(3);
    const mine = await gus.call<{ attempts: { number: number }[] }>(
      "GET",
      `/api/placements/${course.placementId}/my-attempts`,
    );
    expect(mine.body.attempts.map((a) => a.number)).toEqual([1, 2, 3]);
  });
});
