// Rubric items on the paper quiz's text question q1 (100 points), through the real routes on a real Postgres: items
// +5, +3 and -2 applied to four answers, one answer scored by hand; editing +3 -> +1 re-scores exactly the two
// answers that have it (8 -> 6 and 6 -> 4) after a preview that lists exactly those, refuses a stale version with
// 409, keeps every version and a ScoreChange per answer; scores are clamped to 0..100; a group is scored at once;
// a removed item stays on the answers that have it; and a student's released results list the applied items'
// descriptions and points, never a grader note or an item the answer does not have.
import type {
  AttemptView,
  QuestionScore,
  RescorePreview,
  RubricItem,
  RubricItemEditResult,
  RubricScoreResult,
  RubricState,
  ScoreHistory,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let ta: Client;
let instructor: Client;
const students: Client[] = [];
/** Attempts of Ann, Ben, Cat, Dan, Eve, in that order. */
const attempts: string[] = [];
let rubric: Record<"names" | "opacity" | "example", RubricItem>;

const NOTE = "Accept 'alpha' for opacity; SECRET-GRADER-NOTE";
const base = () => `/api/placements/${course.placementId}`;
const items = () => `${base()}/questions/q1/rubric-items`;

async function score(
  who: Client,
  attemptIds: string[],
  itemIds: string[],
  extra: { adjustment?: number; feedback?: string } = {},
) {
  return who.call<RubricScoreResult>("POST", `${base()}/questions/q1/rubric-scores`, {
    attemptIds,
    itemIds,
    ...extra,
  });
}

async function points(attemptId: string): Promise<number | null> {
  const s = await server.ctx.db().questionScore.findUniqueOrThrow({
    where: { attemptId_questionId: { attemptId, questionId: "q1" } },
  });
  return s.points;
}

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "rubric-items");
  ta = await course.member("Tess Assistant", "ta");
  instructor = course.instructor;
  for (const name of ["Ann", "Ben", "Cat", "Dan", "Eve"]) {
    const s = await course.member(name, "student");
    const { attempt } = (await s.call<AttemptView>("POST", `${base()}/attempts`)).body;
    const value = { kind: "text", text: `${name} says DVR shows inner structures.` };
    expect((await s.call("PUT", `/api/attempts/${attempt.id}/answers/q1`, { version: 1, value })).status).toBe(200);
    expect((await s.call("POST", `/api/attempts/${attempt.id}/submit`)).status).toBe(200);
    students.push(s);
    attempts.push(attempt.id);
  }
  const create = async (points: number, description: string, graderNote = "") => {
    const r = await ta.call<RubricItem>("POST", items(), { points, description, graderNote });
    expect(r.status).toBe(201);
    return r.body;
  };
  rubric = {
    names: await create(5, "Names direct volume rendering"),
    opacity: await create(3, "Explains what opacity does", NOTE),
    example: await create(-2, "Gives no example"),
  };
  const [ann, ben, cat, dan] = attempts as [string, string, string, string];
  expect((await score(ta, [ann], [rubric.names.id, rubric.opacity.id])).status).toBe(200);
  expect((await score(ta, [ben], [rubric.names.id, rubric.opacity.id, rubric.example.id])).status).toBe(200);
  expect((await score(ta, [cat], [rubric.names.id, rubric.example.id])).status).toBe(200);
  // Dan is scored by hand, with points that come from no item.
  expect((await ta.call("PUT", `/api/attempts/${dan}/scores/q1`, { points: 50, feedback: "by hand" })).status).toBe(
    200,
  );
});
afterAll(async () => {
  await server?.close();
});

describe("rubric items", () => {
  it("scores answers with the items' points, in position order, written as a staff score with its reason", async () => {
    const [ann, ben, cat, dan] = attempts as [string, string, string, string];
    expect([await points(ann), await points(ben), await points(cat), await points(dan)]).toEqual([8, 6, 3, 50]);
    const row = await server.ctx.db().questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: ben, questionId: "q1" } },
    });
    expect([row.source, row.gradedById, row.reviewedById, row.status]).toEqual([
      "staff",
      ta.userId,
      ta.userId,
      "graded",
    ]);
    const history = await ta.call<ScoreHistory>("GET", `/api/attempts/${ben}/questions/q1/history`);
    expect(history.body.changes.at(-1)?.reason).toBe(
      'rubric items: +5 "Names direct volume rendering", +3 "Explains what opacity does", -2 "Gives no example"',
    );
    const state = await ta.call<RubricState>("GET", `${items()}?attemptIds=${ann},${cat}`);
    expect(state.status).toBe(200);
    expect(state.body.items.map((i) => [i.position, i.points, i.version])).toEqual([
      [0, 5, 1],
      [1, 3, 1],
      [2, -2, 1],
    ]);
    expect(state.body.answers.map((a) => [a.attemptId, a.itemIds.length, a.points])).toEqual([
      [ann, 2, 8],
      [cat, 2, 3],
    ]);
    expect(state.body.canEdit).toBe(false);
  });

  it("clamps the points at 0 and at the question's 100", async () => {
    const eve = attempts[4]!;
    const low = await score(ta, [eve], [rubric.example.id]);
    expect(low.body.scores.map((s) => s.points)).toEqual([0]);
    const high = await score(ta, [eve], [rubric.names.id], { adjustment: 200 });
    expect(high.body.scores.map((s) => s.points)).toEqual([100]);
    const max = await score(ta, [eve], [rubric.names.id, rubric.opacity.id], { adjustment: 99 });
    expect(max.body.scores.map((s) => s.points)).toEqual([100]);
    const adjusted = await score(ta, [eve], [rubric.names.id], { adjustment: -1.5, feedback: "Close." });
    expect(adjusted.body.scores.map((s) => [s.points, s.feedback])).toEqual([[3.5, "Close."]]);
  });

  it("refuses an item of another question and a TA's edit", async () => {
    const eve = attempts[4]!;
    expect((await score(ta, [eve], ["00000000-0000-4000-8000-000000000000"])).status).toBe(400);
    const edit = await ta.call("POST", `${base()}/rubric-items/${rubric.opacity.id}/versions`, {
      expectedVersion: 1,
      points: 1,
    });
    expect(edit.status).toBe(403);
    const notText = await ta.call("POST", `${base()}/questions/q2/rubric-items`, { points: 1, description: "x" });
    expect(notText.status).toBe(400);
  });

  it("previews exactly the answers that have the item, then re-scores exactly those, and refuses a stale version", async () => {
    const [ann, ben, cat, dan] = attempts as [string, string, string, string];
    const preview = await instructor.call<RescorePreview>(
      "GET",
      `${base()}/rubric-items/${rubric.opacity.id}/rescore-preview?points=1`,
    );
    expect(preview.status).toBe(200);
    expect(preview.body.expectedVersion).toBe(1);
    expect(preview.body.answers.map((a) => [a.student.displayName, a.oldPoints, a.newPoints])).toEqual([
      ["Ann", 8, 6],
      ["Ben", 6, 4],
    ]);
    expect(preview.body.changes).toBe(2);
    // The preview writes nothing.
    expect([await points(ann), await points(ben)]).toEqual([8, 6]);

    const applied = await instructor.call<RubricItemEditResult>(
      "POST",
      `${base()}/rubric-items/${rubric.opacity.id}/versions`,
      { expectedVersion: 1, points: 1, reason: "too generous" },
    );
    expect(applied.status).toBe(200);
    expect(applied.body.rescored.map((r) => [r.attemptId, r.oldPoints, r.newPoints])).toEqual([
      [ann, 8, 6],
      [ben, 6, 4],
    ]);
    expect([await points(ann), await points(ben), await points(cat), await points(dan)]).toEqual([6, 4, 3, 50]);
    expect(applied.body.item.versions.map((v) => [v.version, v.points, v.changedBy?.displayName, v.reason])).toEqual([
      [1, 3, "Tess Assistant", "created"],
      [2, 1, "Ina Instructor", "too generous"],
    ]);
    const history = await instructor.call<ScoreHistory>("GET", `/api/attempts/${ann}/questions/q1/history`);
    const last = history.body.changes.at(-1)!;
    expect([last.oldPoints, last.newPoints, last.by?.displayName]).toEqual([8, 6, "Ina Instructor"]);
    expect(last.reason).toBe(
      'rubric item "Explains what opacity does" v1 -> v2: +3 -> +1 points (too generous); now rubric items: ' +
        '+5 "Names direct volume rendering", +1 "Explains what opacity does"',
    );
    const changesOf = async (id: string) =>
      server.ctx.db().scoreChange.count({ where: { attemptId: id, questionId: "q1" } });
    expect([await changesOf(cat), await changesOf(dan)]).toEqual([1, 1]);

    const stale = await instructor.call<{ error: { code: string } }>(
      "POST",
      `${base()}/rubric-items/${rubric.opacity.id}/versions`,
      { expectedVersion: 1, points: 2 },
    );
    expect([stale.status, stale.body.error.code]).toEqual([409, "stale_version"]);
    expect([await points(ann), await points(ben)]).toEqual([6, 4]);
  });

  it("leaves an answer scored by hand after its items alone", async () => {
    const cat = attempts[2]!;
    await instructor.call("PUT", `/api/attempts/${cat}/scores/q1`, { points: 40 });
    const preview = await instructor.call<RescorePreview>(
      "GET",
      `${base()}/rubric-items/${rubric.example.id}/rescore-preview?points=-4`,
    );
    expect(preview.body.answers.map((a) => [a.student.displayName, a.oldPoints, a.newPoints])).toEqual([["Ben", 4, 2]]);
  });

  it("scores a group of answers at once, each the same", async () => {
    const [, , , dan, eve] = attempts as [string, string, string, string, string];
    const r = await score(ta, [eve, dan], [rubric.names.id], { feedback: "Group feedback" });
    expect(r.status).toBe(200);
    expect(r.body.scores.map((s: QuestionScore) => [s.points, s.feedback])).toEqual([
      [5, "Group feedback"],
      [5, "Group feedback"],
    ]);
    expect([await points(eve), await points(dan)]).toEqual([5, 5]);
  });

  it("records what a student had seen when a released answer's item is reworded", async () => {
    const ann = attempts[0]!;
    const now = new Date();
    await server.ctx.db().attempt.update({ where: { id: ann }, data: { releasedAt: now } });
    const item = (await instructor.call<RubricState>("GET", items())).body.items.find((i) => i.id === rubric.names.id)!;
    const edited = await instructor.call<RubricItemEditResult>("POST", `${base()}/rubric-items/${item.id}/versions`, {
      expectedVersion: item.version,
      description: "Names DVR",
    });
    expect(edited.body.rescored.find((r) => r.attemptId === ann)).toMatchObject({
      oldPoints: 6,
      newPoints: 6,
      released: true,
    });
    const history = await instructor.call<ScoreHistory>("GET", `/api/attempts/${ann}/questions/q1/history`);
    expect(history.body.changes.at(-1)?.reason).toBe(
      'rubric item v1 -> v2 reworded; the student had seen +5 "Names direct volume rendering"; now rubric items: ' +
        '+5 "Names DVR", +1 "Explains what opacity does"',
    );
  });

  it("shows a student the applied items' descriptions and points after release, never a grader note", async () => {
    const [ann] = attempts as [string];
    const view = await students[0]!.call<AttemptView>("GET", `/api/attempts/${ann}`);
    const q1 = view.body.results?.questions.find((q) => q.questionId === "q1");
    expect(q1?.criteria.map((c) => [c.label, c.points])).toEqual([
      ["Names DVR", 5],
      ["Explains what opacity does", 1],
    ]);
    expect(q1?.points).toBe(6);
    const text = JSON.stringify(view.body);
    expect(text).not.toContain("SECRET-GRADER-NOTE");
    expect(text).not.toContain("graderNote");
    expect(text).not.toContain("Gives no example");
    // And the rubric routes themselves answer a student with 403, carrying nothing.
    const denied = await students[0]!.call("GET", `${items()}?attemptIds=${ann}`);
    expect(denied.status).toBe(403);
    expect(JSON.stringify(denied.body)).not.toContain("SECRET-GRADER-NOTE");
  });

  it("removes an item from what is offered; answers that have it keep it and its points", async () => {
    const [ann, , , , eve] = attempts as [string, string, string, string, string];
    expect((await ta.call("DELETE", `${base()}/rubric-items/${rubric.opacity.id}`)).status).toBe(403);
    expect((await instructor.call("DELETE", `${base()}/rubric-items/${rubric.opacity.id}`)).status).toBe(204);
    const offered = await ta.call<RubricState>("GET", items());
    expect(offered.body.items.map((i) => i.description)).toEqual(["Names DVR", "Gives no example"]);
    const withAnn = await ta.call<RubricState>("GET", `${items()}?attemptIds=${ann}`);
    expect(withAnn.body.items.map((i) => [i.description, i.deletedAt !== null])).toEqual([
      ["Names DVR", false],
      ["Gives no example", false],
      ["Explains what opacity does", true],
    ]);
    expect(await points(ann)).toBe(6);
    // Not applied to an answer that did not have it; kept where the answer had it.
    expect((await score(ta, [eve], [rubric.opacity.id])).status).toBe(400);
    const kept = await score(ta, [ann], [rubric.names.id, rubric.opacity.id], { adjustment: 1 });
    expect(kept.body.scores.map((s) => s.points)).toEqual([7]);
  });

  it("reorders the offered items (instructors), refusing an order that misses one", async () => {
    const missing = await instructor.call("PUT", `${items()}/order`, { itemIds: [rubric.names.id] });
    expect(missing.status).toBe(400);
    const r = await instructor.call<RubricState>("PUT", `${items()}/order`, {
      itemIds: [rubric.example.id, rubric.names.id],
    });
    expect(r.body.items.map((i) => [i.description, i.position])).toEqual([
      ["Gives no example", 0],
      ["Names DVR", 1],
    ]);
  });

  it("never keeps an item's old points when answers are scored while the item is edited", async () => {
    const racers: string[] = [];
    for (const name of ["Fay", "Gus", "Hal", "Ivy", "Jo", "Kim"]) {
      const st = await course.member(name, "student");
      const { attempt } = (await st.call<AttemptView>("POST", `${base()}/attempts`)).body;
      await st.call("PUT", `/api/attempts/${attempt.id}/answers/q1`, {
        version: 1,
        value: { kind: "text", text: name },
      });
      await st.call("POST", `/api/attempts/${attempt.id}/submit`);
      racers.push(attempt.id);
    }
    const x = (await ta.call<RubricItem>("POST", items(), { points: 10, description: "Raced" })).body;
    expect((await score(ta, racers, [x.id])).status).toBe(200);
    for (let round = 0; round < 3; round++) {
      const item = (await instructor.call<RubricState>("GET", items())).body.items.find((i) => i.id === x.id)!;
      const next = item.points === 10 ? 2 : 10;
      const replies = await Promise.all([
        ...racers.map((id) => score(ta, [id], [x.id], { adjustment: 1 })),
        instructor.call("POST", `${base()}/rubric-items/${x.id}/versions`, {
          expectedVersion: item.version,
          points: next,
        }),
      ]);
      expect(replies.map((r) => r.status)).toEqual(replies.map(() => 200));
      // Whichever came first, each answer ends with the item's new points and its adjustment.
      expect(await Promise.all(racers.map(points))).toEqual(racers.map(() => next + 1));
    }
  });
});
