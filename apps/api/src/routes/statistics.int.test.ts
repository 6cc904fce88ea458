// GET /api/placements/:id/statistics on real Postgres, with scores given the ways they are given: choice scoring at
// submit (through the API), a person (PUT .../scores, through the API) and the grader (writeScore). Two classes:
// the paper quiz, where ten students replay the paper's Table 3 row for Q2 (70.00 ± 45.83); and a three-question
// quiz whose last attempts are item-statistics.test.ts's NumPy fixture (known discrimination and alpha), with
// earlier attempts for first / best / all, staff tags and the paper's survey for splits. Also: attempts on two
// versions of a quiz, the CSV matches the JSON, the OpenAPI entry, 400s.
import { randomUUID } from "node:crypto";
import {
  QuizSchema,
  type AttemptView,
  type GroupStatistics,
  type PlacementStatistics,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { lockAttempt, refreshTotal, writeScore } from "../quiz/grading.ts";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { sixAttemptQuiz, SIX_ATTEMPT_MARKS } from "../analytics/fixtures/six-attempts.ts";

let server: TestServer;
let paper: TestCourse;
let paperTa: Client;
const paperAttempts: string[] = [];
let fixture: TestCourse;
let fixtureTa: Client;
let fixturePlacement: string;
/** The attempt whose c the TA overrides, and each student's user id. */
let lastOfS6 = "";
const users: string[] = [];
const students: Client[] = [];

const six = (x: number | null | undefined) => (x === null || x === undefined ? null : Number(x.toFixed(6)));

async function submit(client: Client, placementId: string, answers: Record<string, unknown>): Promise<string> {
  const start = await client.call<AttemptView>("POST", `/api/placements/${placementId}/attempts`);
  expect(start.status).toBeLessThan(300);
  const id = start.body.attempt.id;
  for (const [questionId, value] of Object.entries(answers))
    expect((await client.call("PUT", `/api/attempts/${id}/answers/${questionId}`, { version: 1, value })).status).toBe(
      200,
    );
  expect((await client.call("POST", `/api/attempts/${id}/submit`)).status).toBe(200);
  return id;
}

/** What the automatic grader does with a score: writeScore and refreshTotal under the attempt's lock. */
async function graderScore(attemptId: string, questionId: string, points: number, maxPoints: number) {
  await server.ctx.db().$transaction(async (tx) => {
    await lockAttempt(tx, attemptId);
    await writeScore(
      tx,
      { attemptId, questionId, maxPoints },
      { status: "graded", points, source: "grader", criteria: [], feedback: "", answerVersion: null, gradedById: null },
      { source: "grader", reason: "graded in the test" },
    );
    await refreshTotal(tx, attemptId);
  });
}

const stats = (who: Client, placementId: string, query = "") =>
  who.call<PlacementStatistics>("GET", `/api/placements/${placementId}/statistics${query}`);

// The three-question quiz: a is a choice (1 point, x correct), b and c are text (1 and 2 points).
const FIXTURE_QUIZ = sixAttemptQuiz(`stats-fixture-${randomUUID().slice(0, 8)}`, "Statistics fixture", "=Z");

/** One attempt with these marks: a by the choice at submit, b by the TA, c by the grader. */
async function fixtureAttempt(student: Client, [a, b, c]: number[], wrong = "y"): Promise<string> {
  const id = await submit(student, fixturePlacement, { a: { kind: "single-choice", optionId: a ? "x" : wrong } });
  expect((await fixtureTa.call("PUT", `/api/attempts/${id}/scores/b`, { points: b })).status).toBe(200);
  await graderScore(id, "c", c!, 2);
  return id;
}

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const db = server.ctx.db();

  paper = await testCourse(server, "statistics-paper");
  paperTa = await paper.member("Tess Assistant", "ta");
  for (let i = 0; i < 10; i++) {
    const student = await paper.member(`Student ${i}`, "student");
    // Seven choose Q2's correct option (c), three a wrong one; student 0 also writes Q1, which waits for a person.
    const answers: Record<string, unknown> = {
      q2: { kind: "single-choice", optionId: [2, 5, 8].includes(i) ? "a" : "c" },
    };
    if (i === 0) answers["q1"] = { kind: "text", text: "Ray casting" };
    paperAttempts.push(await submit(student, paper.placementId, answers));
  }

  await db.quizVersion.create({
    data: {
      quiz: {
        create: { id: FIXTURE_QUIZ.id, title: FIXTURE_QUIZ.title, sourcePath: "test", currentHash: "fixture-hash" },
      },
      contentHash: "fixture-hash",
      schemaVersion: 1,
      content: FIXTURE_QUIZ,
    },
  });
  fixture = await testCourse(server, "statistics-fixture");
  fixtureTa = await fixture.member("Theo Assistant", "ta");
  fixturePlacement = (
    await db.resourceLink.create({
      data: {
        courseId: fixture.courseId,
        resourceLinkId: "quiz-fixture",
        kind: "quiz",
        title: "Week 3, quiz",
        quizId: FIXTURE_QUIZ.id,
      },
    })
  ).id;
  const MARKS = SIX_ATTEMPT_MARKS;
  for (const [i, marks] of MARKS.entries()) {
    const student = await fixture.member(`Fixture student ${i + 1}`, "student");
    users.push(student.userId);
    students.push(student);
    // s2 first scored [0, 1, 1] (a tie with her last, 2 of 4); s4 first scored [1, 1, 2], then nothing.
    if (i === 1) await fixtureAttempt(student, [0, 1, 1]);
    if (i === 3) await fixtureAttempt(student, [1, 1, 2]);
    const id = await fixtureAttempt(student, marks, i === 3 ? "z" : "y");
    if (i === 5) lastOfS6 = id;
  }
  // The paper's survey, after the quiz: the first three have taken a visualization course. Survey answers are
  // S2's to check (survey/); here they split the statistics and fill the survey tables of the CSV.
  expect(
    (
      await fixture.instructor.call("PUT", `/api/placements/${fixturePlacement}/survey/settings`, {
        surveyId: "volumevisual-paper",
        position: "after",
      })
    ).status,
  ).toBe(200);
  for (const [i, student] of students.entries()) {
    const answers = {
      "visualization-course": i < 3 ? "yes" : "no",
      s1: 5 - (i % 3),
      s2: 4,
      s15: 1 + (i % 5),
      s21: "=cmd",
    };
    expect((await student.call("PUT", `/api/placements/${fixturePlacement}/survey/response`, { answers })).status).toBe(
      200,
    );
  }
  // Tags staff set: the first three "=familiar" (a name a spreadsheet would run), the others "novice".
  await db.studentTag.createMany({
    data: users.map((userId, i) => ({ courseId: fixture.courseId, userId, tag: i < 3 ? "=familiar" : "novice" })),
  });
});
afterAll(async () => {
  await server?.close();
});

const question = (g: GroupStatistics, id: string) => g.questions.find((q) => q.questionId === id)!;

describe("the paper quiz, ten students", () => {
  it("replays the paper's Table 3 row for Q2: 70.00, population SD 45.83, sample SD 48.30", async () => {
    const res = await stats(paperTa, paper.placementId);
    expect(res.status).toBe(200);
    expect(res.headers.get("cache-control")).toBe("private, no-store");
    const q2 = question(res.body.groups[0]!, "q2");
    expect([q2.n, q2.mean!.toFixed(2), q2.sdPopulation!.toFixed(2), q2.sdSample!.toFixed(2)]).toEqual([
      10,
      "70.00",
      "45.83",
      "48.30",
    ]);
    expect(q2.options!.map((o) => [o.optionId, o.count])).toEqual([
      ["a", 3],
      ["b", 0],
      ["c", 7],
      ["d", 0],
      ["e", 0],
    ]);
    expect(res.body.groups[0]!.questions.filter((q) => q.datasetRelated)).toHaveLength(12);
  });

  it("leaves Q1's waiting answer out, and its row out of the test, until a person scores it", async () => {
    const before = (await stats(paperTa, paper.placementId)).body.groups[0]!;
    expect([question(before, "q1").n, question(before, "q1").pending]).toEqual([9, 1]);
    expect([before.test.n, before.test.students, before.test.pendingAnswers]).toEqual([9, 9, 1]);
    expect(before.test.mean).toBe(600 / 9);

    // The TA gives 40 points and a free 10 on top: the student gets 50 (the adjustment is inside `points`).
    const scored = await paperTa.call("PUT", `/api/attempts/${paperAttempts[0]}/scores/q1`, {
      points: 40,
      adjustment: 10,
    });
    expect(scored.status).toBe(200);
    const after = (await stats(paperTa, paper.placementId)).body.groups[0]!;
    const q1 = question(after, "q1");
    expect([q1.n, q1.pending, q1.mean, q1.max, q1.sources]).toEqual([10, 0, 5, 50, { auto: 9, grader: 0, staff: 1 }]);
    expect([after.test.n, after.test.pendingAnswers, after.test.mean]).toEqual([10, 0, 75]);
  });
});

describe("the fixture class", () => {
  it("gives the NumPy fixture's discrimination, efficiency and alpha from scores of all three sources", async () => {
    const g = (await stats(fixtureTa, fixturePlacement)).body.groups[0]!;
    expect(g.questions.map((q) => [q.questionId, q.n, six(q.discrimination), six(q.discriminativeEfficiency)])).toEqual(
      [
        ["a", 6, 50, 57.142857],
        ["b", 6, 15.617376, 20],
        ["c", 6, 64.705882, 64.705882],
      ],
    );
    expect([six(g.test.cronbachAlpha), six(g.test.errorRatio), six(g.test.standardError)]).toEqual([
      58.928571, 64.086994, 0.875595,
    ]);
    expect(g.questions.map((q) => q.sources)).toEqual([
      { auto: 6, grader: 0, staff: 0 },
      { auto: 0, grader: 0, staff: 6 },
      { auto: 0, grader: 6, staff: 0 },
    ]);
    expect(g.questions[0]!.options!.map((o) => [o.optionId, o.count, six(o.pointBiserial)])).toEqual([
      ["x", 4, 0.5],
      ["y", 1, 0.158114],
      ["z", 1, -0.790569],
    ]);
  });

  it("counts the first, the last, the best (a tie to the later) or every attempt", async () => {
    const of = async (attempts: string) => {
      const res = await stats(fixtureTa, fixturePlacement, `?attempts=${attempts}`);
      expect(res.body.attempts).toBe(attempts);
      const g = res.body.groups[0]!;
      return [g.test.n, g.test.students, six(g.test.mean), six(question(g, "a").mean)];
    };
    expect(await of("last")).toEqual([6, 6, 2.333333, 0.666667]);
    expect(await of("first")).toEqual([6, 6, 3, 0.666667]);
    expect(await of("best")).toEqual([6, 6, 3, 0.833333]);
    expect(await of("all")).toEqual([8, 6, 2.5, 0.625]);
  });

  it("splits every figure by the staff tags", async () => {
    const res = await stats(fixtureTa, fixturePlacement, "?group=tags");
    expect(res.status).toBe(200);
    expect(res.body.grouping?.id).toBe("tags");
    expect(res.body.groups.map((g) => [g.label, g.test.n, six(g.test.mean)])).toEqual([
      ["All students", 6, 2.333333],
      ["=familiar", 3, 2.666667],
      ["novice", 3, 2],
    ]);
    expect(res.body.groupings.map((g) => g.id)).toContain("tags");
  });

  it("splits every figure, and the survey report, by a survey answer", async () => {
    const res = await stats(fixtureTa, fixturePlacement, "?group=survey:visualization-course");
    expect(res.status).toBe(200);
    expect(res.body.groups.map((g) => [g.label, g.test.n])).toEqual([
      ["All students", 6],
      ["Yes", 3],
      ["No", 3],
    ]);
    expect(res.body.survey?.groups.map((g) => [g.label, g.respondents, g.suppressed])).toEqual([
      ["All respondents", 6, false],
      ["Yes", 3, true],
      ["No", 3, true],
    ]);
  });

  it("changes with a person's override of the grader's score", async () => {
    expect((await fixtureTa.call("PUT", `/api/attempts/${lastOfS6}/scores/c`, { points: 2 })).status).toBe(200);
    const g = (await stats(fixtureTa, fixturePlacement)).body.groups[0]!;
    // NumPy over the six rows with the last one [1, 1, 2].
    expect([six(g.test.cronbachAlpha), six(g.test.mean)]).toEqual([69.565217, 2.5]);
    expect(g.questions.map((q) => six(q.discrimination))).toEqual([55.215763, 28.867513, 86.772183]);
    expect(question(g, "c").sources).toEqual({ auto: 0, grader: 5, staff: 1 });
  });
});

describe("attempts on two versions of a quiz", () => {
  it("takes the current version's questions, matched by id, and scales a score to the current maximum", async () => {
    const db = server.ctx.db();
    const id = `stats-versions-${randomUUID().slice(0, 8)}`;
    const choice = (points: number) => ({
      id: "a",
      kind: "single-choice",
      prompt: "A?",
      points,
      options: [
        { id: "x", text: "X" },
        { id: "y", text: "Y" },
      ],
      correct: "x",
    });
    const version = (hash: string, questions: unknown[]) =>
      db.quizVersion.create({
        data: {
          quizId: id,
          contentHash: hash,
          schemaVersion: 1,
          content: QuizSchema.parse({ schemaVersion: 1, id, title: "Edited mid-term", questions }),
        },
      });
    await db.quiz.create({ data: { id, title: "Edited mid-term", sourcePath: "test", currentHash: "v1" } });
    await version("v1", [choice(1), { id: "b", kind: "text", prompt: "B?", points: 1 }]);
    const placement = await db.resourceLink.create({
      data: { courseId: paper.courseId, resourceLinkId: "quiz-versions", kind: "quiz", title: "", quizId: id },
    });
    const answerA = { a: { kind: "single-choice", optionId: "x" } };
    await submit(await paper.member("Early student", "student"), placement.id, answerA);
    // The file is edited: a is worth 2 now, b is gone and c is new.
    await version("v2", [choice(2), { id: "c", kind: "text", prompt: "C?", points: 1 }]);
    await db.quiz.update({ where: { id }, data: { currentHash: "v2" } });
    await submit(await paper.member("Late student", "student"), placement.id, answerA);

    const g = (await stats(paperTa, placement.id)).body.groups[0]!;
    expect(g.questions.map((q) => [q.questionId, q.maxPoints, q.n, q.mean])).toEqual([
      ["a", 2, 2, 2],
      ["c", 1, 1, 0],
    ]);
    // Only the late student's attempt has every current question.
    expect([g.test.n, g.test.maxScore, g.test.mean]).toEqual([1, 3, 2]);
  });
});

/** RFC 4180: quoted fields with doubled quotes, CRLF between records. */
function parseCsv(textIn: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [];
  let field = "";
  let quoted = false;
  for (let i = 0; i < textIn.length; i++) {
    const ch = textIn[i]!;
    if (quoted) {
      if (ch === '"' && textIn[i + 1] === '"') {
        field += '"';
        i++;
      } else if (ch === '"') quoted = false;
      else field += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ",") {
      row.push(field);
      field = "";
    } else if (ch === "\r" && textIn[i + 1] === "\n") {
      row.push(field);
      rows.push(row);
      row = [];
      field = "";
      i++;
    } else field += ch;
  }
  return rows;
}

/** What a JSON value reads as in the CSV: 4 decimals, empty for null, an apostrophe before a formula. */
function expected(v: unknown): string {
  if (v === null || v === undefined) return "";
  if (typeof v === "number") return String(Math.round(v * 1e4) / 1e4 + 0);
  if (typeof v === "boolean") return String(v);
  if (typeof v !== "string")
    throw new Error(`a cell of the JSON is neither text, a number nor a flag: ${JSON.stringify(v)}`);
  const s = v;
  return /^[=+\-@\t\r]/.test(s) ? `'${s}` : s;
}

describe("the CSV", () => {
  it("matches the JSON, cell by cell, for every table", async () => {
    const json = (await stats(fixtureTa, fixturePlacement, "?group=tags")).body;
    type Row = Record<string, unknown>;
    const tables: Record<string, Row[]> = {
      questions: json.groups.flatMap((g) =>
        g.questions.map((q) => ({
          group: g.label,
          question: q.questionId,
          title: q.title,
          kind: q.kind,
          datasetRelated: q.datasetRelated,
          maxPoints: q.maxPoints,
          n: q.n,
          mean: q.mean,
          meanPercent: q.meanPercent,
          sdPopulation: q.sdPopulation,
          sdSample: q.sdSample,
          median: q.median,
          min: q.min,
          max: q.max,
          facility: q.facility,
          discrimination: q.discrimination,
          discriminativeEfficiency: q.discriminativeEfficiency,
          flags: q.flags.join(" "),
          auto: q.sources.auto,
          grader: q.sources.grader,
          staff: q.sources.staff,
          pending: q.pending,
        })),
      ),
      types: json.groups.flatMap((g) => g.types.map((t) => ({ group: g.label, ...t }))),
      options: json.groups.flatMap((g) =>
        g.questions.flatMap((q) =>
          (q.options ?? []).map((o) => ({
            group: g.label,
            question: q.questionId,
            title: q.title,
            option: o.optionId,
            text: o.text,
            correct: o.correct,
            count: o.count,
            fraction: o.fraction,
            pointBiserial: o.pointBiserial,
          })),
        ),
      ),
      criteria: [],
      survey: json.survey!.groups.flatMap((g) =>
        g.categories.map((c) => ({
          group: g.label,
          respondents: g.respondents,
          suppressed: g.suppressed,
          ...c,
        })),
      ),
      "survey-items": json.survey!.groups.flatMap((g) =>
        g.items.map((i) => ({ group: g.label, item: i.itemId, ...i })),
      ),
    };
    expect(tables["survey"]!.length).toBeGreaterThan(0);
    for (const [table, rows] of Object.entries(tables)) {
      const res = await fixtureTa.call<string>(
        "GET",
        `/api/placements/${fixturePlacement}/statistics?group=tags&format=csv&table=${table}`,
      );
      expect(res.status).toBe(200);
      expect(res.headers.get("content-type")).toBe("text/csv; charset=utf-8");
      expect(res.headers.get("content-disposition")).toBe(
        `attachment; filename="Week-3-quiz-statistics-${table}-tags.csv"`,
      );
      const [header, ...cells] = parseCsv(res.body);
      expect(header![0]).toBe("group");
      expect(cells).toHaveLength(rows.length);
      cells.forEach((line, r) =>
        expect(Object.fromEntries(header!.map((h, c) => [h, line[c]]))).toEqual(
          Object.fromEntries(header!.map((h) => [h, expected(rows[r]![h])])),
        ),
      );
    }
    // 3 groups x 3 questions; the tag a spreadsheet would run, and the option text, are disarmed.
    expect(tables["questions"]).toHaveLength(9);
    expect(tables["options"]!.filter((o) => o["text"] === "=Z")).toHaveLength(3);
  });
});

describe("the OpenAPI document", () => {
  it("names the JSON reply's schema and the CSV download", async () => {
    const doc = (await (await server.fetch("/api/openapi.json")).json()) as {
      paths: Record<string, Record<string, { responses: Record<string, { content: Record<string, unknown> }> }>>;
    };
    expect(doc.paths["/api/placements/{placementId}/statistics"]?.["get"]?.responses["200"]?.content).toEqual({
      "application/json": { schema: { $ref: "#/components/schemas/PlacementStatistics" } },
      "text/csv": { schema: { type: "string", contentMediaType: "text/csv" } },
    });
  });
});

describe("bad requests", () => {
  it("answers 400 with what to do for an unknown attempt choice, table, grouping id or grouping", async () => {
    const bad = async (query: string) => {
      const res = await stats(fixtureTa, fixturePlacement, query);
      return [res.status, (res.body as unknown as { error: { message: string } }).error.message];
    };
    expect((await bad("?attempts=worst"))[0]).toBe(400);
    expect((await bad("?format=csv&table=answers"))[0]).toBe(400);
    expect(await bad("?group=section")).toEqual([
      400,
      expect.stringContaining('a grouping id is "survey:<item id>", "lms:<set id>" or "tags"'),
    ]);
    expect(await bad("?group=survey:nope")).toEqual([
      400,
      'This placement has no grouping "survey:nope"; pick one of: survey:visualization-course, tags.',
    ]);
  });

  it("is not found for a placement of another course, and forbidden to students", async () => {
    expect((await stats(paperTa, fixturePlacement)).status).toBe(404);
    const student = await fixture.member("Fixture student 1", "student");
    expect((await stats(student, fixturePlacement)).status).toBe(403);
  });
});
