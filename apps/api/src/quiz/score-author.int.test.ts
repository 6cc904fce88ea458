// Every way a person scores an answer records that person and the staff attempt view names them, so no score card
// reads "by staff" (web placements/attempt/grader-state.ts scoredBy): scoring by hand, a group score, rubric items,
// an instructor's edit of an item that re-scores answers, a regrade request's new score, and accepting a score. A
// score stored without its author before writeScore required one is named from its history; writeScore refuses a
// person's score without its author.
import type { AttemptView, RubricItem, StaffAttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { lockAttempt, writeScore } from "./grading.ts";

let server: TestServer;
let course: TestCourse;
let tess: Client;
let theo: Client;
/** Attempts of Ann, Ben, Cat, Dan, Eve, in that order, each with a text answer to q1 only. */
const attempts: string[] = [];
const students: Client[] = [];
const base = () => `/api/placements/${course.placementId}`;

/** The q1 score as the staff attempt view shows it, beside the stored author. */
async function q1Author(attemptId: string) {
  const review = await course.instructor.call<StaffAttemptView>("GET", `/api/attempts/${attemptId}/review`);
  expect(review.status).toBe(200);
  const shown = review.body.scores.find((s) => s.questionId === "q1")!;
  const row = await server.ctx.db().questionScore.findUniqueOrThrow({
    where: { attemptId_questionId: { attemptId, questionId: "q1" } },
    select: { gradedById: true },
  });
  return { source: shown.source, points: shown.points, shown: shown.gradedBy, stored: row.gradedById };
}

const named = (who: Client, name: string) => ({ id: who.userId, displayName: name });

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "score-author");
  tess = await course.member("Tess Assistant", "ta");
  theo = await course.member("Theo Assistant", "ta");
  for (const name of ["Ann", "Ben", "Cat", "Dan", "Eve"]) {
    const s = await course.member(name, "student");
    const { attempt } = (await s.call<AttemptView>("POST", `${base()}/attempts`)).body;
    const value = { kind: "text", text: `${name}: DVR composites samples along each ray.` };
    expect((await s.call("PUT", `/api/attempts/${attempt.id}/answers/q1`, { version: 1, value })).status).toBe(200);
    expect((await s.call("POST", `/api/attempts/${attempt.id}/submit`)).status).toBe(200);
    students.push(s);
    attempts.push(attempt.id);
  }
});
afterAll(async () => {
  await server?.close();
});

describe("who scored an answer", () => {
  it("is the person, for a score by hand and for a group score", async () => {
    const [ann, ben, cat] = attempts as [string, string, string];
    expect((await tess.call("PUT", `/api/attempts/${ann}/scores/q1`, { points: 40 })).status).toBe(200);
    expect(await q1Author(ann)).toEqual({
      source: "staff",
      points: 40,
      shown: named(tess, "Tess Assistant"),
      stored: tess.userId,
    });
    const group = await course.instructor.call("POST", `${base()}/questions/q1/group-score`, {
      attemptIds: [ben, cat],
      score: { points: 70, feedback: "Same answer." },
    });
    expect(group.status).toBe(200);
    for (const id of [ben, cat])
      expect(await q1Author(id)).toEqual({
        source: "staff",
        points: 70,
        shown: named(course.instructor, "Ina Instructor"),
        stored: course.instructor.userId,
      });
  });

  it("is the person who applied rubric items, then the instructor whose edit of an item re-scored the answer", async () => {
    const dan = attempts[3]!;
    const created = await tess.call<RubricItem>("POST", `${base()}/questions/q1/rubric-items`, {
      points: 30,
      description: "Names compositing",
    });
    expect(created.status).toBe(201);
    const applied = await theo.call("POST", `${base()}/questions/q1/rubric-scores`, {
      attemptIds: [dan],
      itemIds: [created.body.id],
    });
    expect(applied.status).toBe(200);
    expect(await q1Author(dan)).toEqual({
      source: "staff",
      points: 30,
      shown: named(theo, "Theo Assistant"),
      stored: theo.userId,
    });
    const edit = await course.instructor.call("POST", `${base()}/rubric-items/${created.body.id}/versions`, {
      expectedVersion: 1,
      points: 25,
      reason: "too generous",
    });
    expect(edit.status).toBe(200);
    expect(await q1Author(dan)).toEqual({
      source: "staff",
      points: 25,
      shown: named(course.instructor, "Ina Instructor"),
      stored: course.instructor.userId,
    });
  });

  it("is the person who answered a regrade request with a new score, and stays theirs when another accepts it", async () => {
    const ann = attempts[0]!;
    expect((await course.instructor.call("POST", `/api/attempts/${ann}/release`)).status).toBe(200);
    const asked = await students[0]!.call<{ id: string }>("POST", `/api/attempts/${ann}/regrade-requests`, {
      questionId: "q1",
      message: "I also named the transfer function.",
    });
    expect(asked.status).toBe(201);
    const resolved = await theo.call("POST", `/api/regrade-requests/${asked.body.id}/resolve`, {
      reply: "Yes: 15 more.",
      score: { target: "question", points: 55 },
    });
    expect(resolved.status).toBe(200);
    expect(await q1Author(ann)).toEqual({
      source: "staff",
      points: 55,
      shown: named(theo, "Theo Assistant"),
      stored: theo.userId,
    });
    const accepted = await tess.call("POST", `${base()}/questions/q1/answers/${ann}/accept`);
    expect(accepted.status).toBe(200);
    expect((await q1Author(ann)).shown).toEqual(named(theo, "Theo Assistant"));
  });
});

describe("a person's score stored without its author", () => {
  it("is named from its history, and by whoever accepts it where the history names nobody", async () => {
    const [, ben, , , eve] = attempts as [string, string, string, string, string];
    const db = server.ctx.db();
    // As rows written before writeScore required an author read: Ben's has the group score's change by Ina.
    await db.questionScore.update({
      where: { attemptId_questionId: { attemptId: ben, questionId: "q1" } },
      data: { gradedById: null },
    });
    expect((await q1Author(ben)).shown).toEqual(named(course.instructor, "Ina Instructor"));
    // Eve's was written with no person in its history either.
    await db.questionScore.update({
      where: { attemptId_questionId: { attemptId: eve, questionId: "q1" } },
      data: { status: "graded", points: 10, source: "staff", gradedById: null },
    });
    expect(await q1Author(eve)).toEqual({ source: "staff", points: 10, shown: null, stored: null });
    expect((await tess.call("POST", `${base()}/questions/q1/answers/${eve}/accept`)).status).toBe(200);
    expect(await q1Author(eve)).toEqual({
      source: "staff",
      points: 10,
      shown: named(tess, "Tess Assistant"),
      stored: tess.userId,
    });
  });

  it("cannot be written: writeScore refuses a person's score that names nobody", async () => {
    const cat = attempts[2]!;
    const db = server.ctx.db();
    const write = db.$transaction(async (tx) => {
      await lockAttempt(tx, cat);
      await writeScore(
        tx,
        { attemptId: cat, questionId: "q1", maxPoints: 100 },
        {
          status: "graded",
          points: 5,
          source: "staff",
          criteria: [],
          feedback: "",
          answerVersion: 1,
          gradedById: null,
        },
        { source: "staff", reason: "no author" },
      );
    });
    await expect(write).rejects.toThrow("a person's score of q1 must name its author (gradedById)");
    expect((await q1Author(cat)).points).toBe(70);
  });
});
