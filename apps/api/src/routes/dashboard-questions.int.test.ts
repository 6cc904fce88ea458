// Grading one question across students through the API (routes/dashboard-questions.ts): the queue holds each
// student's latest submitted attempt in the placement's stable random order; identical text answers form one
// group; a TA in anonymous grading never receives a student's name; accepting keeps the grader's points and
// source and writes no score change; a group is scored at once; a free adjustment is clamped to the question.
import type { AttemptView, GradingAnswer, GroupScoreResult, QuestionQueue, Quiz } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { gradingOrderKey, studentAlias } from "../dashboard/aliases.ts";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let ta: Client;
const students: { name: string; client: Client; attemptId: string }[] = [];
// Three read the same once case, punctuation, whitespace and compatibility forms are set aside; one differs; one
// answered nothing.
const TEXTS = ["Ray casting!", "ray  CASTING", "Ｒａｙ casting", "Marching cubes.", ""];
const NAMES = ["Zoë Quell", "Yusuf Brandt", "Xia Moreau", "Wendell Okafor", "Valentina Rossi"];
let q18Initial: unknown;

async function submitted(client: Client, text: string, params?: unknown): Promise<string> {
  const start = await client.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
  const id = start.body.attempt.id;
  if (text) await client.call("PUT", `/api/attempts/${id}/answers/q1`, { version: 1, value: { kind: "text", text } });
  if (params)
    await client.call("PUT", `/api/attempts/${id}/answers/q18`, {
      version: 1,
      value: { kind: "parameter-task", params },
    });
  expect((await client.call("POST", `/api/attempts/${id}/submit`)).status).toBe(200);
  return id;
}

/** Stands in for the automatic grader: q18 graded with these points per criterion (30, 30, 20, 20 at most). */
async function graderScores(attemptId: string, points: [number, number, number, number]) {
  const ids = ["cutting", "color", "lighting", "distance"];
  const max = [30, 30, 20, 20];
  await server.ctx.db().questionScore.update({
    where: { attemptId_questionId: { attemptId, questionId: "q18" } },
    data: {
      status: "graded",
      source: "grader",
      points: points.reduce((a, b) => a + b, 0),
      criteria: ids.map((id, i) => ({
        id,
        label: id,
        points: points[i],
        maxPoints: max[i],
        comment: "",
        pending: false,
      })),
    },
  });
}

const queue = (who: Client, questionId: string) =>
  who.call<QuestionQueue>("GET", `/api/placements/${course.placementId}/questions/${questionId}/queue`);

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "question-grading");
  ta = await course.member("Tess Assistant", "ta");
  const quiz = await course.instructor.call<Quiz>("GET", `/api/placements/${course.placementId}/quiz`);
  const q18 = quiz.body.questions.find((q) => q.id === "q18");
  if (q18?.kind !== "parameter-task") throw new Error("q18 is a parameter task");
  q18Initial = q18.scene.initial;
  for (const [i, name] of NAMES.entries()) {
    const client = await course.member(name, "student");
    // The first student's first attempt says something else: only the latest submitted attempt is graded.
    if (i === 0) await submitted(client, "An older answer");
    const attemptId = await submitted(client, TEXTS[i]!, i < 3 ? q18Initial : undefined);
    students.push({ name, client, attemptId });
  }
});
afterAll(async () => {
  await server?.close();
});

describe("the question queue", () => {
  it("lists each student's latest submitted attempt once, in the placement's stable random order", async () => {
    const { gradingSalt } = await server.ctx
      .db()
      .resourceLink.findUniqueOrThrow({ where: { id: course.placementId }, select: { gradingSalt: true } });
    const expected = [...students]
      .sort((a, b) =>
        gradingOrderKey(gradingSalt, a.client.userId) < gradingOrderKey(gradingSalt, b.client.userId) ? -1 : 1,
      )
      .map((s) => s.attemptId);
    const res = await queue(ta, "q1");
    expect(res.status).toBe(200);
    expect(res.body.attempts).toBe("latest-submitted");
    expect(res.body.items.map((i) => i.attemptId)).toEqual(expected);
    expect(res.body.items.find((i) => i.attemptId === students[0]!.attemptId)?.attemptNumber).toBe(2);
    expect(res.body.progress).toEqual({ reviewed: 0, total: 5 });
    // The same order on every call.
    expect((await queue(course.instructor, "q1")).body.items.map((i) => i.attemptId)).toEqual(expected);
  });

  it("groups text answers that are the same but for case, punctuation, whitespace and NFKC", async () => {
    const res = await queue(ta, "q1");
    expect(res.body.groups).toHaveLength(1);
    const order = res.body.items.map((i) => i.attemptId);
    const members = students.slice(0, 3).map((s) => s.attemptId);
    expect(res.body.groups[0]!.attemptIds).toEqual(order.filter((id) => members.includes(id)));
    expect(res.body.items.filter((i) => i.groupId === res.body.groups[0]!.id)).toHaveLength(3);
  });

  it("names students by alias only to a TA when the placement grades anonymously", async () => {
    const salt = (
      await server.ctx
        .db()
        .resourceLink.findUniqueOrThrow({ where: { id: course.placementId }, select: { gradingSalt: true } })
    ).gradingSalt;
    const named = await queue(ta, "q1");
    expect(named.body.anonymous).toBe(false);
    expect(named.body.items.map((i) => i.student.name).sort()).toEqual([...NAMES].sort());
    expect(
      (
        await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
          anonymousGrading: true,
        })
      ).status,
    ).toBe(200);
    try {
      const hidden = await queue(ta, "q1");
      const answer = await ta.call<GradingAnswer>(
        "GET",
        `/api/placements/${course.placementId}/questions/q1/answers/${students[1]!.attemptId}`,
      );
      expect(hidden.body.anonymous).toBe(true);
      for (const text of [JSON.stringify(hidden.body), JSON.stringify(answer.body)])
        for (const name of NAMES) expect(text).not.toContain(name);
      expect(answer.body.student).toEqual({
        label: studentAlias(salt, students[1]!.client.userId),
        alias: studentAlias(salt, students[1]!.client.userId),
        name: null,
      });
      // Instructors still see who answered.
      const instructor = await queue(course.instructor, "q1");
      expect(instructor.body.items.map((i) => i.student.name).sort()).toEqual([...NAMES].sort());
    } finally {
      await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {});
    }
  });

  it("accepts the grader's score: reviewed, same points and source, no score change", async () => {
    const id = students[3]!.attemptId;
    const db = server.ctx.db();
    const before = await db.questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: id, questionId: "q2" } },
    });
    const changes = await db.scoreChange.count({ where: { attemptId: id, questionId: "q2" } });
    const res = await ta.call<GradingAnswer>(
      "POST",
      `/api/placements/${course.placementId}/questions/q2/answers/${id}/accept`,
    );
    expect(res.status).toBe(200);
    expect(res.body.reviewed).toBe(true);
    const after = await db.questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: id, questionId: "q2" } },
    });
    expect([after.points, after.source, after.status, after.reviewedById]).toEqual([
      before.points,
      before.source,
      "graded",
      ta.userId,
    ]);
    expect(await db.scoreChange.count({ where: { attemptId: id, questionId: "q2" } })).toBe(changes);
    expect((await queue(ta, "q2")).body.progress).toEqual({ reviewed: 1, total: 5 });
  });

  it("refuses to accept a score the grader has not given yet", async () => {
    const res = await ta.call(
      "POST",
      `/api/placements/${course.placementId}/questions/q18/answers/${students[0]!.attemptId}/accept`,
    );
    expect(res.status).toBe(409);
  });

  it("shows the submitted values each criterion checks", async () => {
    const res = await ta.call<GradingAnswer>(
      "GET",
      `/api/placements/${course.placementId}/questions/q18/answers/${students[0]!.attemptId}`,
    );
    expect(res.body.mode).toBe("dvr");
    expect(res.body.checks.map((c) => c.id)).toEqual(["cutting", "color", "lighting", "distance"]);
    const cutting = res.body.checks[0]!.values;
    expect(cutting.map((v) => v.submitted)).toEqual(["0-1", "0-1", "0-1", "100%"]);
    expect(res.body.checks[2]!.values).toEqual([
      { name: "lighting", expected: "on", submitted: "off" },
      { name: "diffuse", expected: "at least 0.4", submitted: "0.7" },
    ]);
  });

  it("groups parameter answers with the same points per criterion and scores a group at once, clamped", async () => {
    const [a, b, c] = students.slice(0, 3).map((s) => s.attemptId) as [string, string, string];
    await graderScores(a, [30, 0, 20, 20]);
    await graderScores(b, [30, 0, 20, 20]);
    await graderScores(c, [30, 30, 20, 20]);
    const q = await queue(ta, "q18");
    expect(q.body.groups).toHaveLength(1);
    expect([...q.body.groups[0]!.attemptIds].sort()).toEqual([a, b].sort());

    const criteria = [
      { id: "cutting", points: 30 },
      { id: "color", points: 10, comment: "The orange is close enough." },
      { id: "lighting", points: 20 },
      { id: "distance", points: 20 },
    ];
    const res = await ta.call<GroupScoreResult>(
      "POST",
      `/api/placements/${course.placementId}/questions/q18/group-score`,
      { attemptIds: [a, b], score: { criteria, adjustment: -5, feedback: "Same answer, same score." } },
    );
    expect(res.status).toBe(200);
    expect(res.body.scores.map((s) => [s.attemptId, s.points, s.source])).toEqual([
      [a, 75, "staff"],
      [b, 75, "staff"],
    ]);
    const after = await queue(ta, "q18");
    expect(after.body.groups).toEqual([]);
    expect(after.body.progress).toEqual({ reviewed: 2, total: 5 });

    // A positive adjustment cannot take the score above the question's 100 points.
    const over = await ta.call<{ points: number }>("PUT", `/api/attempts/${c}/scores/q18`, {
      criteria: criteria.map((x) => ({ ...x, points: x.id === "color" ? 30 : x.points })),
      adjustment: 15,
      feedback: "",
    });
    expect(over.body.points).toBe(100);
    const stored = await server.ctx.db().questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: c, questionId: "q18" } },
    });
    expect([stored.adjustment, stored.reviewedById]).toEqual([15, ta.userId]);
  });

  it("refuses a group that names an attempt of another placement, scoring none", async () => {
    const other = await testCourse(server, "question-grading-other");
    const stranger = await other.member("Stranger", "student");
    const start = await stranger.call<AttemptView>("POST", `/api/placements/${other.placementId}/attempts`);
    await stranger.call("POST", `/api/attempts/${start.body.attempt.id}/submit`);
    const mine = students[4]!.attemptId;
    const res = await ta.call("POST", `/api/placements/${course.placementId}/questions/q1/group-score`, {
      attemptIds: [mine, start.body.attempt.id],
      score: { points: 50 },
    });
    expect(res.status).toBe(404);
    const s = await server.ctx.db().questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: mine, questionId: "q1" } },
    });
    expect(s.source).not.toBe("staff");
  });
});
