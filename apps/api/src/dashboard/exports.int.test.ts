// The CSV exports on a real Postgres, byte for byte: the scores per student and question with each criterion's
// points (the latest submitted attempt), and the gradebook with the released totals, names that would be formulas
// guarded and cells with commas, quotes and line breaks quoted.
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { studentAlias } from "./aliases.ts";
import { attemptWith, graderScored, rosterMember, subjectOf } from "./testing/class-fixture.ts";

let server: TestServer;
let course: TestCourse;
let ta: Client;
let ann: Client;
let mal: Client;
let annAttempt: string;
let malAttempt: string;
const db = () => server.ctx.db();
const BOM = "\uFEFF";
const QUESTIONS = Array.from({ length: 21 }, (_, i) => `q${i + 1}`);

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "exports");
  ta = await course.member("Tara TA", "ta");
  ann = await course.member("Ann, B.", "student");
  mal = await course.member('=HYPERLINK("http://x")', "student");
  await db().user.update({ where: { id: ann.userId }, data: { email: "ann@example.edu" } });
  await db().user.update({ where: { id: mal.userId }, data: { email: "@mal@example.edu" } });
  annAttempt = await attemptWith(course, ann, { q2: "correct", q1: "text", q6: "initial" });
  await graderScored(server, annAttempt, "q6", 55.5, {
    criteria: [
      { id: "color", label: "Color", points: 30, maxPoints: 50, comment: "", pending: false },
      { id: "view", label: "View", points: 25.5, maxPoints: 50, comment: "", pending: false },
    ],
    feedback: "-2 for the view",
  });
  const scored = await ta.call("PUT", `/api/attempts/${annAttempt}/scores/q1`, {
    points: 80,
    feedback: 'Good, "mostly".\nSee the lecture.',
  });
  expect(scored.status).toBe(200);
  malAttempt = await attemptWith(course, mal, { q2: "wrong" });
  await rosterMember(server, course, { subject: await subjectOf(server, ann.userId), displayName: "Ann, B." });
  await rosterMember(server, course, { subject: "lms-eve", displayName: "+Eve", email: "eve@example.edu" });
}, 120_000);
afterAll(async () => {
  await server?.close();
});

/** The reply's bytes decoded as UTF-8 with the byte order mark kept, so the comparison is byte for byte. */
const csv = async (who: Client, name: "scores" | "gradebook") => {
  const res = await server.fetch(`/api/placements/${course.placementId}/exports/${name}.csv`, {
    headers: { cookie: who.cookie ?? "" },
  });
  return {
    status: res.status,
    type: res.headers.get("content-type"),
    disposition: res.headers.get("content-disposition"),
    text: new TextDecoder("utf-8", { ignoreBOM: true }).decode(await res.arrayBuffer()),
  };
};

const CHOICE = new Set(["q2", "q3", "q5", "q7", "q9", "q13", "q16", "q19"]);
/** The row submit writes for a question left unanswered (choice questions are scored without a sentence). */
const unanswered = (student: string, q: string) =>
  `${student},1,${q},0,100,auto,graded,,${CHOICE.has(q) ? "" : "No answer was saved."}\r\n`;

describe("the scores CSV", () => {
  it("has one row per student and question with criteria, escaped and guarded", async () => {
    const got = await csv(ta, "scores");
    expect(got.status).toBe(200);
    expect(got.type).toBe("text/csv; charset=utf-8");
    expect(got.disposition).toBe('attachment; filename="quiz-scores.csv"');
    const annName = '"Ann, B."';
    const malName = `"'=HYPERLINK(""http://x"")"`;
    const annRows = QUESTIONS.map((q) =>
      q === "q1"
        ? `${annName},1,q1,80,100,staff,graded,,"Good, ""mostly"".\nSee the lecture."\r\n`
        : q === "q2"
          ? `${annName},1,q2,100,100,auto,graded,,\r\n`
          : q === "q6"
            ? `${annName},1,q6,55.5,100,grader,graded,color:30; view:25.5,'-2 for the view\r\n`
            : unanswered(annName, q),
    );
    const malRows = QUESTIONS.map((q) =>
      q === "q2" ? `${malName},1,q2,0,100,auto,graded,,\r\n` : unanswered(malName, q),
    );
    // Sorted by name: "=..." before "Ann".
    expect(got.text).toBe(
      `${BOM}student,attempt,question,points,max,source,status,criteria,feedback\r\n${malRows.join("")}${annRows.join("")}`,
    );
  });

  it("names students by alias where grading is anonymous for the caller", async () => {
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, { anonymousGrading: true });
    try {
      const { gradingSalt } = await db().resourceLink.findUniqueOrThrow({ where: { id: course.placementId } });
      const got = await csv(ta, "scores");
      const aliases = new Set(
        got.text
          .split("\r\n")
          .slice(1, -1)
          .map((line) => line.split(",")[0]),
      );
      expect(aliases).toEqual(new Set([studentAlias(gradingSalt, ann.userId), studentAlias(gradingSalt, mal.userId)]));
      // The gradebook names everyone: instructors only, then.
      expect((await csv(ta, "gradebook")).status).toBe(403);
      expect((await csv(course.instructor, "gradebook")).status).toBe(200);
    } finally {
      await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
        anonymousGrading: false,
      });
    }
  });
});

describe("the gradebook CSV", () => {
  it("lists every student with the released total only", async () => {
    const header = `${BOM}name,email,lms_subject,total,max,percent\r\n`;
    // Test subjects are "<course>:<name>": both names need quoting.
    const annSubject = `"${await subjectOf(server, ann.userId)}"`;
    const malSubject = `"${(await subjectOf(server, mal.userId)).replace(/"/g, '""')}"`;
    expect(annSubject).toMatch(/^"exports-[0-9a-f-]{36}:Ann, B\."$/);
    const before = await csv(course.instructor, "gradebook");
    expect(before.disposition).toBe('attachment; filename="quiz-gradebook.csv"');
    // Nothing released yet: no totals. Eve is on the roster and never started.
    expect(before.text).toBe(
      header +
        `'+Eve,eve@example.edu,lms-eve,,2100,\r\n` +
        `"'=HYPERLINK(""http://x"")",'@mal@example.edu,${malSubject},,2100,\r\n` +
        `"Ann, B.",ann@example.edu,${annSubject},,2100,\r\n`,
    );
    // Ann's q1 was scored and her q6 graded, so her attempt is complete: 100 + 80 + 55.5.
    expect((await course.instructor.call("POST", `/api/attempts/${annAttempt}/release`)).status).toBe(200);
    expect((await csv(course.instructor, "gradebook")).text).toBe(
      header +
        `'+Eve,eve@example.edu,lms-eve,,2100,\r\n` +
        `"'=HYPERLINK(""http://x"")",'@mal@example.edu,${malSubject},,2100,\r\n` +
        `"Ann, B.",ann@example.edu,${annSubject},235.5,2100,11.2\r\n`,
    );
    expect(malAttempt).toBeTruthy();
  });
});
