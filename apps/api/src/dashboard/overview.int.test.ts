// The grading overview on a real Postgres: each cell's state for every way an answer can stand, the latest
// submitted attempt per student, roster students who never started, progress per question, anonymous grading
// for TAs and instructors, and the time a class of 200 by 21 questions takes.
import type { GradingOverview, OverviewStudent } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { studentAlias } from "./aliases.ts";
import { RELEASE_REFUSED } from "./release.ts";
import { attemptWith, graderFailed, graderScored, rosterMember, subjectOf } from "./testing/class-fixture.ts";

let server: TestServer;
let course: TestCourse;
let ta: Client;
const ids: Record<string, string> = {};
const users: Record<string, Client> = {};

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "overview");
  ta = await course.member("Tess TA", "ta");
  await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, { attemptsAllowed: 3 });
  for (const name of ["Ann", "Bob", "Cara", "Dan"]) users[name] = await course.member(name, "student");
  // Ann: a choice question right, a text answer waiting for a person, a parameter answer the grader scored.
  ids["ann"] = await attemptWith(course, users["Ann"]!, { q2: "correct", q1: "text", q6: "initial" });
  await graderScored(server, ids["ann"], "q6", 40);
  // Bob: a text answer a TA scored, a parameter answer the grader failed on, one a person accepted.
  ids["bob"] = await attemptWith(course, users["Bob"]!, { q1: "text", q6: "initial", q8: "initial" });
  await graderFailed(server, ids["bob"], "q6");
  await graderScored(server, ids["bob"], "q8", 70, { reviewedBy: ta.userId });
  expect((await ta.call("PUT", `/api/attempts/${ids["bob"]}/scores/q1`, { points: 50 })).status).toBe(200);
  // Cara: a first attempt with a wrong choice and a parameter answer still queued, a second one running.
  ids["cara1"] = await attemptWith(course, users["Cara"]!, { q2: "wrong", q10: "initial" });
  ids["cara2"] = await attemptWith(course, users["Cara"]!, { q2: "correct" }, false);
  // Dan started and never submitted.
  ids["dan"] = await attemptWith(course, users["Dan"]!, {}, false);
  // The roster: Ann (matched to her user), Eve who never opened the quiz; a TA and a student who left are not listed.
  await rosterMember(server, course, { subject: await subjectOf(server, users["Ann"]!.userId), displayName: "Ann" });
  await rosterMember(server, course, { subject: "lms-eve", displayName: "Eve Early", email: "eve@example.edu" });
  await rosterMember(server, course, { subject: "lms-tom", displayName: "Tom TA", role: "ta" });
  await rosterMember(server, course, { subject: "lms-lea", displayName: "Lea Left", status: "inactive" });
}, 120_000);
afterAll(async () => {
  await server?.close();
});

const overview = async (who: Client, query = "") => {
  const res = await who.call<GradingOverview>("GET", `/api/placements/${course.placementId}/grading-overview${query}`);
  expect(res.status).toBe(200);
  return res.body;
};
const states = (s: OverviewStudent | undefined) =>
  Object.fromEntries((s?.cells ?? []).filter((c) => c.state !== "not_answered").map((c) => [c.questionId, c.state]));

describe("the grading overview", () => {
  it("gives each cell its state and points, and lists every student once", async () => {
    const o = await overview(ta);
    const row = (name: string) => o.students.find((s) => s.name === name);
    expect(o.students.map((s) => [s.name, s.progress])).toEqual([
      ["Ann", "submitted"],
      ["Bob", "submitted"],
      ["Cara", "submitted"],
      ["Dan", "in_progress"],
      ["Eve Early", "not_started"],
    ]);
    expect(states(row("Ann"))).toEqual({ q1: "needs_review", q2: "auto", q6: "grader" });
    expect(states(row("Bob"))).toEqual({ q1: "staff", q6: "failed", q8: "reviewed" });
    expect(states(row("Cara"))).toEqual({ q2: "auto", q10: "queued" });
    expect(row("Ann")?.cells.find((c) => c.questionId === "q6")).toEqual({
      questionId: "q6",
      state: "grader",
      points: 40,
      maxPoints: 100,
      released: false,
    });
    expect([row("Ann")?.points, row("Bob")?.points, row("Cara")?.points]).toEqual([140, 120, 0]);
    // Cara's row is her latest submitted attempt (1), while attempt 2 runs.
    expect(row("Cara")).toMatchObject({ attempts: 2, running: true, attempt: { id: ids["cara1"], number: 1 } });
    expect(row("Dan")).toMatchObject({ attempt: null, attempts: 1, running: true, cells: [] });
    expect(row("Eve Early")).toMatchObject({ userId: null, attempts: 0, cells: [] });
    expect(o.counts).toEqual({
      students: 5,
      notStarted: 1,
      inProgress: 1,
      submitted: 3,
      cells: {
        grader: 1,
        needs_review: 1,
        staff: 1,
        reviewed: 1,
        auto: 2,
        queued: 1,
        failed: 1,
        not_answered: 55,
      },
    });
  });

  it("counts progress per question: reviewed means a person's score, an accepted one, or nothing to review", async () => {
    const o = await overview(ta);
    const q = (id: string) => o.questions.find((x) => x.id === id);
    expect(q("q1")).toMatchObject({ number: 1, kind: "text", reviewed: 2, total: 3, needsReview: 1, failed: 0 });
    expect(q("q2")).toMatchObject({ reviewed: 3, total: 3, needsReview: 0, failed: 0, released: 0, releasable: 3 });
    expect(q("q6")).toMatchObject({ reviewed: 1, total: 3, needsReview: 0, failed: 1 });
    expect(q("q8")).toMatchObject({ reviewed: 3, total: 3 });
    expect(q("q10")).toMatchObject({ reviewed: 2, total: 3 });
    expect(o.questions).toHaveLength(21);
    expect(o.release).toEqual({ allowed: false, reason: RELEASE_REFUSED, taCanRelease: false });
    expect(o.gradePassback).toBe("no_lms");
  });

  it("shows TAs aliases under anonymous grading, and instructors names unless they hide them", async () => {
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, { anonymousGrading: true });
    try {
      const { gradingSalt } = await server.ctx
        .db()
        .resourceLink.findUniqueOrThrow({ where: { id: course.placementId } });
      const forTa = await overview(ta);
      expect(forTa.names).toEqual({ anonymousGrading: true, hidden: true, canToggle: false });
      const annAlias = studentAlias(gradingSalt, users["Ann"]!.userId);
      const annRow = forTa.students.find((s) => s.alias === annAlias);
      expect(annRow).toMatchObject({ name: annAlias, key: annAlias, userId: null, attempt: { id: ids["ann"] } });
      const text = JSON.stringify(forTa);
      for (const name of ["Ann", "Bob", "Cara", "Dan", "Eve Early", users["Ann"]!.userId])
        expect(text).not.toContain(name);
      // A TA cannot ask for names.
      expect((await overview(ta, "?names=show")).names.hidden).toBe(true);
      const forInstructor = await overview(course.instructor);
      expect(forInstructor.names).toEqual({ anonymousGrading: true, hidden: false, canToggle: true });
      expect(forInstructor.students.map((s) => s.name)).toContain("Ann");
      expect((await overview(course.instructor, "?names=hide")).students.map((s) => s.name)).toContain(annAlias);
    } finally {
      await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
        anonymousGrading: false,
      });
    }
  });
});

describe("a class of 200", () => {
  it("loads 200 students by 21 questions in a few statements", async () => {
    const big = await testCourse(server, "overview-200");
    const db = server.ctx.db();
    const placement = await db.resourceLink.findUniqueOrThrow({ where: { id: big.placementId } });
    const version = await db.quizVersion.findFirstOrThrow({ where: { quizId: placement.quizId! } });
    const now = new Date();
    // Written directly: 200 students through the API would take minutes and measure the submit, not the overview.
    for (let i = 0; i < 200; i++) {
      const user = await db.user.create({
        data: {
          issuer: "https://lms.test.example",
          clientId: "test-client",
          subject: `big-${big.courseId}-${i}`,
          displayName: `Student ${String(i).padStart(3, "0")}`,
        },
      });
      const attempt = await db.attempt.create({
        data: {
          resourceLinkId: big.placementId,
          userId: user.id,
          quizVersionId: version.id,
          number: 1,
          status: "submitted",
          seed: i,
          submittedAt: now,
          maxScore: 2100,
        },
      });
      await db.answer.createMany({
        data: Array.from({ length: 21 }, (_, q) => ({
          attemptId: attempt.id,
          questionId: `q${q + 1}`,
          version: 1,
          value: { kind: "text", text: "x" },
        })),
      });
      await db.questionScore.createMany({
        data: Array.from({ length: 21 }, (_, q) => ({
          attemptId: attempt.id,
          questionId: `q${q + 1}`,
          status: q % 3 === 0 ? ("pending" as const) : ("graded" as const),
          points: q % 3 === 0 ? null : 50,
          maxPoints: 100,
          source: q % 3 === 0 ? null : ("grader" as const),
        })),
      });
    }
    const path = `/api/placements/${big.placementId}/grading-overview`;
    await big.instructor.call("GET", path); // warm the quiz cache and the connection pool
    const times: number[] = [];
    let body: GradingOverview | undefined;
    for (let run = 0; run < 5; run++) {
      const t0 = performance.now();
      const res = await big.instructor.call<GradingOverview>("GET", path);
      times.push(performance.now() - t0);
      body = res.body;
    }
    times.sort((a, b) => a - b);
    console.log(
      `grading overview, 200 students x 21 questions: median ${times[2]!.toFixed(0)} ms, max ${times[4]!.toFixed(0)} ms`,
    );
    expect(body?.students).toHaveLength(200);
    expect(body?.counts.cells).toMatchObject({ grader: 200 * 14, needs_review: 200 * 7 });
    expect(times[2]).toBeLessThan(1000);
  }, 180_000);
});
