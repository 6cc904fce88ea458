// Students' regrade requests end to end on the API: refused before release and for other people's attempts, one
// open request per question, criteria checked against the question's rubric; staff's queue with its counts; a TA's
// reply with a new score written through the score history (with the request's id) and sent to the LMS as the new
// total; escalation, after which only an instructor resolves; and what the student reads back.
import type {
  AttemptView,
  RegradeRequest,
  RegradeRequestList,
  RegradeRequestQueue,
  StaffRegradeRequest,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client, Reply } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { studentAlias } from "./aliases.ts";

let server: TestServer;
let course: TestCourse;
let student: Client;
let classmate: Client;
let ta: Client;
let attemptId: string;

const code = (r: Reply) => (r.body as { error?: { code: string } }).error?.code;
const ask = (who: Client, body: unknown, id = attemptId) =>
  who.call<RegradeRequest>("POST", `/api/attempts/${id}/regrade-requests`, body);
const resolve = (who: Client, requestId: string, body: unknown) =>
  who.call<StaffRegradeRequest>("POST", `/api/regrade-requests/${requestId}/resolve`, body);
const latestOutbox = async () =>
  (await server.ctx.db().gradeOutbox.findMany({ where: { attemptId }, orderBy: { createdAt: "desc" }, take: 1 }))[0]
    ?.scoreGiven;
const scoreOf = (questionId: string) =>
  server.ctx.db().questionScore.findUniqueOrThrow({ where: { attemptId_questionId: { attemptId, questionId } } });

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "regrade-requests");
  student = await course.member("Sara", "student");
  classmate = await course.member("Carl", "student");
  ta = await course.member("Tom", "ta");
  const view = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
  attemptId = view.attempt.id;
  await student.call("PUT", `/api/attempts/${attemptId}/answers/q1`, {
    version: 1,
    value: { kind: "text", text: "A transfer function maps data values to color and opacity." },
  });
  expect((await student.call("POST", `/api/attempts/${attemptId}/submit`)).status).toBe(200);
  // Every other question is unanswered (0 points at submit); staff score q1 and, per criterion, q6.
  expect((await ta.call("PUT", `/api/attempts/${attemptId}/scores/q1`, { points: 40 })).status).toBe(200);
  const q6 = { leaves: 10, branches: 20, basin: 5, image: 30 };
  const criteria = Object.entries(q6).map(([id, points]) => ({ id, points }));
  expect((await ta.call("PUT", `/api/attempts/${attemptId}/scores/q6`, { criteria })).status).toBe(200);
});
afterAll(async () => {
  await server?.close();
});

describe("regrade requests", () => {
  it("are refused before release with a clear message, and for other people's attempts", async () => {
    const early = await ask(student, { questionId: "q1", message: "Please look again." });
    expect([early.status, code(early)]).toEqual([409, "not_released"]);
    expect((early.body as unknown as { error: { message: string } }).error.message).toBe(
      "You can ask for a regrade once this question's score is released; it is not released yet.",
    );
    expect((await course.instructor.call("POST", `/api/attempts/${attemptId}/release`)).status).toBe(200);
    expect(await latestOutbox()).toBe(105);
    expect((await ask(classmate, { questionId: "q1", message: "Mine?" })).status).toBe(404);
    expect((await ask(ta, { questionId: "q1", message: "As staff" })).status).toBe(403);
    expect(await server.ctx.db().regradeRequest.count({ where: { attemptId } })).toBe(0);
  });

  it("check the message and the criterion against the question's rubric", async () => {
    const cases: [unknown, number, string][] = [
      [{ questionId: "q1", message: "   " }, 400, "invalid_request"],
      [{ questionId: "q1", message: "x".repeat(2001) }, 400, "invalid_request"],
      [{ questionId: "q2", criterionId: "a", message: "The option was right." }, 400, "unknown_criterion"],
      [{ questionId: "q6", criterionId: "nope", message: "This one." }, 400, "unknown_criterion"],
      [{ questionId: "q99", message: "No such question." }, 404, "not_found"],
    ];
    for (const [body, status, c] of cases) {
      const r = await ask(student, body);
      expect([r.status, code(r)], JSON.stringify(body).slice(0, 80)).toEqual([status, c]);
    }
    expect(await server.ctx.db().regradeRequest.count({ where: { attemptId } })).toBe(0);
  });

  let onQ1: RegradeRequest;
  let onQ6: RegradeRequest;
  it("accept one open request per question, and show staff the queue with counts and scores", async () => {
    const first = await ask(student, { questionId: "q1", message: "  I named both color and opacity.  " });
    expect(first.status).toBe(201);
    onQ1 = first.body;
    expect([onQ1.status, onQ1.message, onQ1.criterionId, onQ1.oldPoints, onQ1.newPoints]).toEqual([
      "open",
      "I named both color and opacity.",
      null,
      40,
      null,
    ]);
    const again = await ask(student, { questionId: "q1", message: "Hello?" });
    expect([again.status, code(again)]).toEqual([409, "regrade_request_open"]);
    const second = await ask(student, { questionId: "q6", criterionId: "image", message: "It looks the same." });
    expect(second.status).toBe(201);
    onQ6 = second.body;
    expect([onQ6.criterionId, onQ6.criterionLabel, onQ6.oldPoints]).toEqual([
      "image",
      "The rendering resembles the reference",
      65,
    ]);

    const queue = await ta.call<RegradeRequestQueue>("GET", `/api/placements/${course.placementId}/regrade-requests`);
    expect(queue.status).toBe(200);
    expect(queue.body.counts).toEqual({ open: 2, escalated: 0, resolved: 0 });
    expect(
      queue.body.requests.map((r) => [r.questionId, r.student.displayName, r.score, r.criterionScore, r.message]),
    ).toEqual([
      ["q1", "Sara", { points: 40, maxPoints: 100 }, null, "I named both color and opacity."],
      ["q6", "Sara", { points: 65, maxPoints: 100 }, { points: 30, maxPoints: 45 }, "It looks the same."],
    ]);
    const other = await (
      await testCourse(server, "regrade-requests-y")
    ).instructor.call("GET", `/api/placements/${course.placementId}/regrade-requests`);
    expect(other.status).toBe(404);
  });

  it("take a TA's reply with a new score into the history and send the new total to the LMS", async () => {
    const res = await resolve(ta, onQ1.id, {
      reply: "You are right: 15 more.",
      score: { target: "question", points: 55 },
    });
    expect(res.status).toBe(200);
    expect([res.body.status, res.body.reply, res.body.newPoints, res.body.resolvedBy?.displayName]).toEqual([
      "resolved",
      "You are right: 15 more.",
      55,
      "Tom",
    ]);
    const s = await scoreOf("q1");
    expect([s.points, s.adjustment, s.source, s.gradedById, s.reviewedById]).toEqual([
      55,
      15,
      "staff",
      ta.userId,
      ta.userId,
    ]);
    const changes = await server.ctx.db().scoreChange.findMany({ where: { attemptId, regradeRequestId: onQ1.id } });
    expect(changes.map((c) => [c.questionId, c.oldPoints, c.newPoints, c.byUserId, c.reason])).toEqual([
      ["q1", 40, 55, ta.userId, "regrade request: You are right: 15 more."],
    ]);
    expect((await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attemptId } })).score).toBe(120);
    expect(await latestOutbox()).toBe(120);
    const twice = await resolve(course.instructor, onQ1.id, { reply: "Again" });
    expect([twice.status, code(twice)]).toEqual([409, "already_resolved"]);
  });

  it("once escalated, are resolved by an instructor only, here with a new score for the criterion", async () => {
    const up = await ta.call<StaffRegradeRequest>("POST", `/api/regrade-requests/${onQ6.id}/escalate`, {
      note: "Image scores are yours to judge.",
    });
    expect([up.status, up.body.status, up.body.escalationNote, up.body.escalatedBy?.displayName]).toEqual([
      200,
      "escalated",
      "Image scores are yours to judge.",
      "Tom",
    ]);
    const queue = await ta.call<RegradeRequestQueue>("GET", `/api/placements/${course.placementId}/regrade-requests`);
    expect(queue.body.counts).toEqual({ open: 0, escalated: 1, resolved: 1 });
    const byTa = await resolve(ta, onQ6.id, { reply: "No." });
    expect(byTa.status).toBe(403);
    const tooMuch = await resolve(course.instructor, onQ6.id, {
      reply: "More.",
      score: { target: "criterion", points: 46 },
    });
    expect([tooMuch.status, tooMuch.body.status]).toEqual([400, undefined]);
    const ok = await resolve(course.instructor, onQ6.id, {
      reply: "Close enough: 40 of 45.",
      score: { target: "criterion", points: 40 },
    });
    expect([ok.status, ok.body.newPoints, ok.body.criterionScore]).toEqual([200, 75, { points: 40, maxPoints: 45 }]);
    const s = await scoreOf("q6");
    expect(s.points).toBe(75);
    expect((s.criteria as { id: string; points: number }[]).map((c) => [c.id, c.points])).toEqual([
      ["leaves", 10],
      ["branches", 20],
      ["basin", 5],
      ["image", 40],
    ]);
    expect(await latestOutbox()).toBe(130);
    const again = await ta.call("POST", `/api/regrade-requests/${onQ6.id}/escalate`, { note: "Again" });
    expect([again.status, code(again)]).toEqual([409, "not_open"]);
  });

  it("show the student the status and the reply, never the escalation note, and allow a new request", async () => {
    const mine = await student.call<RegradeRequestList>("GET", `/api/attempts/${attemptId}/regrade-requests`);
    expect(mine.body.requests.map((r) => [r.questionId, r.status, r.reply, r.oldPoints, r.newPoints])).toEqual([
      ["q1", "resolved", "You are right: 15 more.", 40, 55],
      ["q6", "resolved", "Close enough: 40 of 45.", 65, 75],
    ]);
    expect(JSON.stringify(mine.body)).not.toContain("Image scores are yours to judge.");
    const view = await student.call<AttemptView>("GET", `/api/attempts/${attemptId}`);
    expect([view.body.attempt.score, view.body.results?.questions.find((q) => q.questionId === "q1")?.points]).toEqual([
      130, 55,
    ]);
    expect((await classmate.call("GET", `/api/attempts/${attemptId}/regrade-requests`)).status).toBe(404);
    expect((await ask(student, { questionId: "q1", message: "One more thing." })).status).toBe(201);
  });

  it("are resolved once when two people answer at the same time", async () => {
    const open = await server.ctx.db().regradeRequest.findFirstOrThrow({ where: { attemptId, status: "open" } });
    const replies = await Promise.all([
      resolve(ta, open.id, { reply: "From the TA.", score: { target: "question", points: 60 } }),
      resolve(course.instructor, open.id, { reply: "From the instructor.", score: { target: "question", points: 70 } }),
    ]);
    expect(replies.map((r) => r.status).sort()).toEqual([200, 409]);
    const winner = replies.find((r) => r.status === 200)!.body;
    const changes = await server.ctx.db().scoreChange.findMany({ where: { regradeRequestId: open.id } });
    expect(changes.map((c) => c.newPoints)).toEqual([winner.newPoints]);
    expect((await scoreOf("q1")).points).toBe(winner.newPoints);
  });

  it("name students by their alias for TAs under anonymous grading, by name for instructors", async () => {
    const db = server.ctx.db();
    const placement = await db.resourceLink.update({
      where: { id: course.placementId },
      data: { settings: { anonymousGrading: true } },
    });
    const names = async (who: Client) =>
      (
        await who.call<RegradeRequestQueue>("GET", `/api/placements/${course.placementId}/regrade-requests`)
      ).body.requests.map((r) => r.student.displayName);
    const alias = studentAlias(placement.gradingSalt, student.userId);
    expect(alias).toMatch(/^Student [0-9A-Z]{5}$/);
    expect(await names(ta)).toEqual([alias, alias, alias]);
    expect(await names(course.instructor)).toEqual(["Sara", "Sara", "Sara"]);
    await db.resourceLink.update({ where: { id: course.placementId }, data: { settings: {} } });
  });

  it("are open once a question is released on its own, before the whole attempt", async () => {
    const other = (await classmate.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
    expect((await classmate.call("POST", `/api/attempts/${other.attempt.id}/submit`)).status).toBe(200);
    const before = await ask(classmate, { questionId: "q2", message: "Choice." }, other.attempt.id);
    expect(code(before)).toBe("not_released");
    await server.ctx.db().questionScore.update({
      where: { attemptId_questionId: { attemptId: other.attempt.id, questionId: "q2" } },
      data: { releasedAt: new Date() },
    });
    expect((await ask(classmate, { questionId: "q2", message: "Choice." }, other.attempt.id)).status).toBe(201);
    expect(code(await ask(classmate, { questionId: "q3", message: "Other." }, other.attempt.id))).toBe("not_released");
  });

  it("take one of two requests for the same question sent at the same time", async () => {
    const both = await Promise.all([
      ask(student, { questionId: "q4", message: "First tab." }),
      ask(student, { questionId: "q4", message: "Second tab." }),
    ]);
    expect(both.map((r) => r.status).sort()).toEqual([201, 409]);
    expect(await server.ctx.db().regradeRequest.count({ where: { attemptId, questionId: "q4" } })).toBe(1);
  });
});
