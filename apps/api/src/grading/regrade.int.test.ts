// Regrades and releases against a real server, Postgres and the real grader. A changed rubric (a new quiz
// version) is noticed, previewed per student with old and new scores and how many change, applied only on
// request, never over a person's score, and kept in each score's history; a released attempt's new total goes to
// the LMS outbox. The release policy: held for staff by default, or automatic once an attempt is fully graded.
import type {
  AttemptView,
  ParameterTask,
  Quiz,
  Regrade,
  RegradeList,
  StaffAttemptView,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import {
  initialAnswer,
  queueSettled,
  referenceAnswer,
  startTestWorker,
  submitTasks,
  waitFor,
  type TestWorker,
} from "../testing/grading.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";

let server: TestServer;
let course: TestCourse;
let worker: TestWorker;
let ta: Client;
let originalHash: string;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "regrade");
  ta = await course.member("Tomas TA", "ta");
  // The TA releases below (dashboard/release.ts: only instructors may unless the course lets TAs).
  await server.ctx.db().course.update({ where: { id: course.courseId }, data: { taCanRelease: true } });
  await server.ctx.db().gradingJob.deleteMany({}); // this file owns the queue while it runs
  originalHash = (await server.ctx.db().quiz.findUniqueOrThrow({ where: { id: PAPER_QUIZ } })).currentHash;
  worker = startTestWorker(server);
});
afterAll(async () => {
  // Other test files expect the shipped quiz to be current again.
  await server?.ctx.db().quiz.update({ where: { id: PAPER_QUIZ }, data: { currentHash: originalHash } });
  await worker?.close();
  await server?.close();
});

const db = () => server.ctx.db();
const scoreOf = (attemptId: string, questionId: string) =>
  db().questionScore.findUniqueOrThrow({ where: { attemptId_questionId: { attemptId, questionId } } });

/** Scores what a person must (text questions and manual criteria), so the attempt can be fully graded. */
async function scoreTheRest(attemptId: string): Promise<void> {
  const review = (await ta.call<StaffAttemptView>("GET", `/api/attempts/${attemptId}/review`)).body;
  for (const s of review.scores.filter((s) => s.status !== "graded")) {
    const q = review.quiz.questions.find((x) => x.id === s.questionId)!;
    const body =
      q.kind === "parameter-task"
        ? { criteria: s.criteria.map((c) => ({ id: c.id, points: c.pending ? c.maxPoints : c.points })) }
        : { points: 50, feedback: "Half right." };
    expect((await ta.call("PUT", `/api/attempts/${attemptId}/scores/${q.id}`, body)).status).toBe(200);
  }
}

/** Installs a new version of the paper quiz (as an edited quiz file would) with `edit` applied. */
async function newVersion(edit: (quiz: Quiz) => void): Promise<string> {
  const current = await quizVersion(db(), await currentQuizVersionId(db(), PAPER_QUIZ));
  const quiz = structuredClone(current.quiz);
  edit(quiz);
  const hash = `test-${Date.now()}-${Math.random()}`;
  const v = await db().quizVersion.create({
    data: { quizId: PAPER_QUIZ, contentHash: hash, schemaVersion: 1, content: quiz },
  });
  await db().quiz.update({ where: { id: PAPER_QUIZ }, data: { currentHash: hash } });
  return v.id;
}

describe("regrading after the rubric changed", () => {
  let kept: string;
  let changed: string;
  let unchanged: string;
  let versionId: string;
  let regrade: Regrade;

  beforeAll(async () => {
    kept = (await submitTasks(server, course, "Keira Kept", referenceAnswer)).attemptId;
    changed = (await submitTasks(server, course, "Chen Changed", referenceAnswer)).attemptId;
    unchanged = (await submitTasks(server, course, "Una Unchanged", initialAnswer)).attemptId;
    await queueSettled(server, [kept, changed, unchanged]);
    expect(
      (await ta.call("PUT", `/api/attempts/${kept}/scores/q10`, { points: 95, feedback: "Checked by hand." })).status,
    ).toBe(200);
    await scoreTheRest(changed);
    expect((await ta.call("POST", `/api/attempts/${changed}/release`)).status).toBe(200);
    // The new quiz file asks for a sampling rate of at least 4: the reference's 3 loses those 20 points.
    versionId = await newVersion((quiz) => {
      const q10 = quiz.questions.find((q) => q.id === "q10") as ParameterTask;
      const sampling = q10.rubric.criteria.find((c) => c.id === "sampling");
      if (sampling?.kind !== "parameter-range") throw new Error("q10 has no sampling criterion");
      sampling.min = 4;
    });
  });

  it("notices which questions' rubric changed since the answers were graded", async () => {
    const list = (await ta.call<RegradeList>("GET", `/api/placements/${course.placementId}/regrades`)).body;
    expect(list.currentVersionId).toBe(versionId);
    expect(list.rubricChanged).toEqual([{ questionId: "q10", attempts: 3, fromVersionIds: [expect.any(String)] }]);
  });

  it("previews each student's old and new score, and how many change, before anything changes", async () => {
    const before = await scoreOf(changed, "q10");
    const created = await ta.call<Regrade>("POST", `/api/placements/${course.placementId}/regrades`, {
      questionId: "q10",
      reason: "The reference needs a sampling rate of 4.",
    });
    expect(created.status).toBe(201);
    expect(created.body).toMatchObject({ state: "preparing", quizVersionId: versionId, questionId: "q10" });
    regrade = await waitFor("the preview", async () => {
      const r = (await ta.call<Regrade>("GET", `/api/placements/${course.placementId}/regrades/${created.body.id}`))
        .body;
      return r.state === "ready" ? r : null;
    });
    expect(regrade.counts).toEqual({ total: 3, ready: 3, failed: 0, changes: 1, kept: 1 });
    const item = (attemptId: string) => regrade.items.find((i) => i.attemptId === attemptId)!;
    expect(item(changed)).toMatchObject({ oldPoints: before.points, newPoints: before.points! - 20, changes: true });
    expect(item(kept)).toMatchObject({ oldSource: "staff", oldPoints: 95, kept: true, changes: false });
    expect(item(unchanged)).toMatchObject({ changes: false, kept: false });
    expect(item(unchanged).newPoints).toBe(item(unchanged).oldPoints);
    // A preview changes nothing.
    expect((await scoreOf(changed, "q10")).points).toBe(before.points);
  });

  it("applies on an instructor's word only, keeps a person's score, and records every change", async () => {
    const outboxBefore = await db().gradeOutbox.count({ where: { attemptId: changed } });
    const before = await scoreOf(changed, "q10");
    const path = `/api/placements/${course.placementId}/regrades/${regrade.id}/apply`;
    expect((await ta.call("POST", path)).status).toBe(403);
    const applied = await course.instructor.call<Regrade>("POST", path);
    expect(applied.status).toBe(200);
    expect(applied.body.state).toBe("applied");
    expect((await course.instructor.call("POST", path)).status).toBe(409);

    expect(await scoreOf(changed, "q10")).toMatchObject({ points: before.points! - 20, source: "grader" });
    expect(await scoreOf(kept, "q10")).toMatchObject({ points: 95, source: "staff" });
    const history = await db().scoreChange.findMany({
      where: { attemptId: changed, questionId: "q10" },
      orderBy: { at: "asc" },
    });
    expect(history.at(-1)).toMatchObject({
      regradeId: regrade.id,
      oldPoints: before.points,
      newPoints: before.points! - 20,
      byUserId: course.instructor.userId,
      reason: "regrade: The reference needs a sampling rate of 4.",
    });
    expect(
      await db().scoreChange.count({ where: { attemptId: unchanged, questionId: "q10", regradeId: regrade.id } }),
    ).toBe(0);
    // The released attempt's new total goes to the LMS.
    const outbox = await db().gradeOutbox.findMany({ where: { attemptId: changed }, orderBy: { createdAt: "asc" } });
    expect(outbox).toHaveLength(outboxBefore + 1);
    const attempt = await db().attempt.findUniqueOrThrow({ where: { id: changed } });
    expect(outbox.at(-1)).toMatchObject({ scoreGiven: attempt.score, gradingProgress: "FullyGraded" });
    // The history route tells staff the same.
    const route = await ta.call<{ changes: { source: string; regradeId: string | null }[] }>(
      "GET",
      `/api/attempts/${changed}/questions/q10/history`,
    );
    expect(route.body.changes.map((c) => c.source)).toEqual(["grader", "grader"]);
    // Nothing is left to regrade for q10 (the kept score is a person's).
    const list = (await ta.call<RegradeList>("GET", `/api/placements/${course.placementId}/regrades`)).body;
    expect(list.rubricChanged).toEqual([]);
  });

  it("regrades choice questions at once when their key changes, and can be cancelled", async () => {
    await newVersion((quiz) => {
      const q2 = quiz.questions.find((q) => q.id === "q2");
      if (q2?.kind !== "single-choice") throw new Error("q2 is not single choice");
      q2.correct = "b";
    });
    const created = await ta.call<Regrade>("POST", `/api/placements/${course.placementId}/regrades`, {
      questionId: "q2",
    });
    expect(created.body.state).toBe("ready");
    expect(created.body.counts.total).toBe(3);
    const cancel = await course.instructor.call<Regrade>(
      "POST",
      `/api/placements/${course.placementId}/regrades/${created.body.id}/cancel`,
    );
    expect(cancel.body.state).toBe("cancelled");
    expect(
      (await course.instructor.call("POST", `/api/placements/${course.placementId}/regrades/${created.body.id}/apply`))
        .status,
    ).toBe(409);
  });

  it("refuses a regrade that would change what a question is worth, and a text question", async () => {
    await newVersion((quiz) => {
      const q6 = quiz.questions.find((q) => q.id === "q6") as ParameterTask;
      q6.points = 50;
      q6.rubric.criteria = [{ ...q6.rubric.criteria[0]!, points: 50 }];
    });
    const worth = await ta.call<{ error: { message: string } }>(
      "POST",
      `/api/placements/${course.placementId}/regrades`,
      {
        questionId: "q6",
      },
    );
    expect(worth.status).toBe(400);
    expect(worth.body.error.message).toMatch(/worth 100 points .* and 50 in this one/);
    const text = await ta.call("POST", `/api/placements/${course.placementId}/regrades`, { questionId: "q1" });
    expect(text.status).toBe(400);
  });
});

describe("the release policy", () => {
  beforeAll(async () => {
    await db().quiz.update({ where: { id: PAPER_QUIZ }, data: { currentHash: originalHash } });
  });

  it("holds scores for staff by default; tells the LMS the submission at once, as waiting for a person", async () => {
    const { attemptId } = await submitTasks(server, course, "Hal Held", referenceAnswer);
    await queueSettled(server, [attemptId]);
    await scoreTheRest(attemptId);
    const attempt = await db().attempt.findUniqueOrThrow({ where: { id: attemptId } });
    expect(attempt.score).not.toBeNull();
    expect(attempt.releasedAt).toBeNull();
    const outbox = await db().gradeOutbox.findMany({ where: { attemptId } });
    expect(outbox.map((o) => [o.activityProgress, o.gradingProgress])).toEqual([["Submitted", "PendingManual"]]);
  });

  it("releases automatically once an attempt is fully graded, and at once what is already graded", async () => {
    const held = await db().attempt.findFirstOrThrow({
      where: { resourceLinkId: course.placementId, user: { displayName: "Hal Held" } },
    });
    const set = await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
      releasePolicy: "auto",
    });
    expect(set.status).toBe(200);
    expect((await db().attempt.findUniqueOrThrow({ where: { id: held.id } })).releasedAt).not.toBeNull();

    const s = await submitTasks(server, course, "Ava Auto", referenceAnswer);
    await queueSettled(server, [s.attemptId]);
    expect((await db().attempt.findUniqueOrThrow({ where: { id: s.attemptId } })).releasedAt).toBeNull();
    await scoreTheRest(s.attemptId);
    const attempt = await db().attempt.findUniqueOrThrow({ where: { id: s.attemptId } });
    expect(attempt.releasedAt).not.toBeNull();
    const outbox = await db().gradeOutbox.findMany({
      where: { attemptId: s.attemptId },
      orderBy: { createdAt: "asc" },
    });
    expect(outbox.map((o) => [o.activityProgress, o.gradingProgress, o.scoreGiven])).toEqual([
      ["Submitted", "PendingManual", null],
      ["Completed", "FullyGraded", attempt.score],
    ]);
    // The student now sees the grader's images and sentences.
    const view = (await s.client.call<AttemptView>("GET", `/api/attempts/${s.attemptId}`)).body;
    const q6 = view.results!.questions.find((q) => q.questionId === "q6")!;
    expect(q6.images?.student).toMatch(/images\/student\.png\?v=/);
    expect(q6.criteria.every((c) => c.comment.length > 0)).toBe(true);
    expect((await server.fetch(q6.images!.difference, { headers: { cookie: s.client.cookie! } })).status).toBe(200);
  });
});
