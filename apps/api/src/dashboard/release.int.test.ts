// Release per question and TA release permission on a real Postgres: a TA is refused (403) on every release route
// until an instructor lets TAs release; a released question shows its score to its students and nothing of the
// others; an attempt whose questions are all released is released and its total goes to the outbox, and an
// attempt not released sends no score.
import type { AttemptView, GradingOverview, QuestionReleaseResult, ReleaseReply } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { attemptWith, graderScored } from "./testing/class-fixture.ts";

let server: TestServer;
let course: TestCourse;
let ta: Client;
let ann: Client;
let finn: Client;
let annAttempt: string;
let finnAttempt: string;
const db = () => server.ctx.db();

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "release");
  ta = await course.member("Tia TA", "ta");
  ann = await course.member("Ann", "student");
  finn = await course.member("Finn", "student");
  // Ann: q2 right (100), q1 waiting for a person, q6 scored by the grader (40, with a criterion's sentence).
  annAttempt = await attemptWith(course, ann, { q2: "correct", q1: "text", q6: "initial" });
  await graderScored(server, annAttempt, "q6", 40, {
    criteria: [{ id: "color", label: "Color", points: 40, maxPoints: 100, comment: "Close.", pending: false }],
    feedback: "Nearly.",
  });
  // Finn answers q2 right and nothing else: fully graded at submit (100 of 2100).
  finnAttempt = await attemptWith(course, finn, { q2: "correct" });
}, 120_000);
afterAll(async () => {
  await server?.close();
});

const releaseQ = (who: Client, q: string) =>
  who.call<QuestionReleaseResult & { error?: { code: string; message: string } }>(
    "POST",
    `/api/placements/${course.placementId}/questions/${q}/release`,
  );
const scoreRows = (attemptId: string) => db().gradeOutbox.findMany({ where: { attemptId, scoreGiven: { not: null } } });

describe("who may release", () => {
  it("refuses a TA on every release route until the instructor lets TAs release", async () => {
    const refused = [
      await releaseQ(ta, "q2"),
      await ta.call("POST", `/api/placements/${course.placementId}/release`, {}),
      await ta.call("POST", `/api/attempts/${finnAttempt}/release`),
    ];
    expect(refused.map((r) => [r.status, (r.body as { error: { code: string } }).error.code])).toEqual([
      [403, "release_not_allowed"],
      [403, "release_not_allowed"],
      [403, "release_not_allowed"],
    ]);
    const overview = await ta.call<GradingOverview>("GET", `/api/placements/${course.placementId}/grading-overview`);
    expect(overview.body.release).toMatchObject({ allowed: false, taCanRelease: false });
    expect(
      await db().questionScore.count({
        where: { attemptId: { in: [annAttempt, finnAttempt] }, releasedAt: { not: null } },
      }),
    ).toBe(0);

    expect((await ta.call("PUT", "/api/course/ta-release", { taCanRelease: true })).status).toBe(403);
    const set = await course.instructor.call("PUT", "/api/course/ta-release", { taCanRelease: true });
    expect(set.body).toEqual({ taCanRelease: true });
    expect((await course.instructor.call("GET", "/api/course/ta-release")).body).toEqual({ taCanRelease: true });
    const after = await ta.call<GradingOverview>("GET", `/api/placements/${course.placementId}/grading-overview`);
    expect(after.body.release).toEqual({ allowed: true, reason: null, taCanRelease: true });
  });
});

describe("release per question", () => {
  it("shows one question's graded scores to their students and nothing of the other questions", async () => {
    const outboxBefore = await scoreRows(annAttempt);
    const r = await releaseQ(ta, "q6");
    expect(r.status).toBe(200);
    expect(r.body).toMatchObject({
      questionId: "q6",
      // Ann's q6 (the grader's 40) and Finn's unanswered q6 (0); nothing waits on q6.
      released: 2,
      notGraded: 0,
      attemptsReleased: [],
      by: { id: ta.userId, displayName: "Tia TA" },
    });
    expect(Date.parse(r.body.at)).toBeGreaterThan(Date.now() - 60_000);

    const view = (await ann.call<AttemptView>("GET", `/api/attempts/${annAttempt}`)).body;
    expect(view.attempt).toMatchObject({ releasedAt: null, score: null });
    expect(view.results).toEqual({
      score: 40,
      maxScore: 100,
      questions: [
        {
          questionId: "q6",
          points: 40,
          maxPoints: 100,
          feedback: "Nearly.",
          criteria: [{ id: "color", label: "Color", points: 40, maxPoints: 100, comment: "Close.", pending: false }],
          images: null,
        },
      ],
    });
    // No total and nothing new for the LMS while the attempt is not released.
    expect(await scoreRows(annAttempt)).toEqual(outboxBefore);
    // Releasing again changes nothing.
    expect((await releaseQ(ta, "q6")).body).toMatchObject({ released: 0, notGraded: 0, attemptsReleased: [] });
  });

  it("skips answers not graded yet", async () => {
    const r = await releaseQ(ta, "q1");
    expect(r.body).toMatchObject({ released: 1, notGraded: 1, attemptsReleased: [] }); // Finn's empty q1; Ann's waits
    const q1 = await db().questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: annAttempt, questionId: "q1" } },
    });
    expect(q1.releasedAt).toBeNull();
    expect(
      await ann
        .call<AttemptView>("GET", `/api/attempts/${annAttempt}`)
        .then((v) => v.body.results?.questions.map((q) => q.questionId)),
    ).toEqual(["q6"]);
  });

  it("releases an attempt once its last question is released, and sends its total to the LMS", async () => {
    // Every question of Finn's but q2 and q3 is released by now or here; q2 then q3 complete it.
    for (const q of [
      "q4",
      "q5",
      "q7",
      "q8",
      "q9",
      "q10",
      "q11",
      "q12",
      "q13",
      "q14",
      "q15",
      "q16",
      "q17",
      "q18",
      "q19",
      "q20",
      "q21",
    ])
      expect((await releaseQ(course.instructor, q)).body.attemptsReleased).toEqual([]);
    expect((await releaseQ(course.instructor, "q2")).body).toMatchObject({ released: 2, attemptsReleased: [] });
    expect(await scoreRows(finnAttempt)).toEqual([]);
    const last = await releaseQ(course.instructor, "q3");
    expect(last.body).toMatchObject({ released: 2, notGraded: 0, attemptsReleased: [finnAttempt] });
    const finnView = (await finn.call<AttemptView>("GET", `/api/attempts/${finnAttempt}`)).body;
    expect(finnView.attempt).toMatchObject({ score: 100, maxScore: 2100 });
    expect(finnView.attempt.releasedAt).not.toBeNull();
    expect(finnView.results).toMatchObject({ score: 100, maxScore: 2100 });
    expect(finnView.results?.questions).toHaveLength(21);
    expect((await scoreRows(finnAttempt)).map((o) => [o.scoreGiven, o.scoreMaximum, o.gradingProgress])).toEqual([
      [100, 2100, "FullyGraded"],
    ]);
    // Ann's q1 still waits for a person: her attempt stays unreleased and sends no score.
    expect(await scoreRows(annAttempt)).toEqual([]);
  });

  it("reveals the key of a released question only, where the placement reveals keys", async () => {
    const other = await testCourse(server, "release-key");
    // One attempt, keys after the last one: the student may see keys once scores show.
    await other.instructor.call("PUT", `/api/placements/${other.placementId}/settings`, {
      attemptsAllowed: 1,
      revealAnswers: "after_last_attempt",
    });
    const rita = await other.member("Rita", "student");
    const id = await attemptWith(other, rita, { q2: "wrong" });
    const q2 = await other.instructor.call("POST", `/api/placements/${other.placementId}/questions/q2/release`);
    expect(q2.status).toBe(200);
    const view = (await rita.call<AttemptView>("GET", `/api/attempts/${id}`)).body;
    expect(view.results?.questions.map((q) => [q.questionId, q.points, q.correctOptionIds])).toEqual([
      ["q2", 0, ["c"]],
    ]);
    // Nothing of another question, its key included, is in the reply.
    expect(JSON.stringify(view.results)).not.toContain('"q3"');
  });

  it("answers 404 for a question the quiz does not have", async () => {
    expect((await releaseQ(course.instructor, "q99")).status).toBe(404);
  });

  it("releases whole attempts with who did it when, and sets every question's release", async () => {
    expect((await ta.call("PUT", `/api/attempts/${annAttempt}/scores/q1`, { points: 10 })).status).toBe(200);
    const r = await ta.call<ReleaseReply>("POST", `/api/placements/${course.placementId}/release`, {});
    expect(r.body).toMatchObject({
      released: [annAttempt, finnAttempt].sort(),
      notReleased: [],
      by: { id: ta.userId },
    });
    expect(await db().questionScore.count({ where: { attemptId: annAttempt, releasedAt: null } })).toBe(0);
    expect((await scoreRows(annAttempt)).map((o) => o.scoreGiven)).toEqual([150]);
  });
});
