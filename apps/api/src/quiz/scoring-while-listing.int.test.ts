// A TA scores the 13 questions of the paper quiz that wait for a person (6 text answers, 7 parameter tasks) in a row,
// while the settings page refreshes what it shows after every save (the attempts list, accommodations, the grader's
// queue and the attempt under review), on a real Postgres. The 13th score completes the attempt's total. Every
// reply is 200: a list read while a score is being written must never fail. The list writes one thing, the
// submission of running attempts past their deadline; it must not wait for, or fail on, another transaction that
// holds such an attempt.
import type { AttemptView, ParameterTask, StaffAttemptList } from "@volumevisual/quiz-schema";
import pg from "pg";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { quizVersion } from "./quiz-store.ts";

const TEXT = ["q1", "q4", "q11", "q15", "q17", "q21"];
const PARAMETER = ["q6", "q8", "q10", "q12", "q14", "q18", "q20"];

let server: TestServer;
let course: TestCourse;
let ta: Client;
const attempts: string[] = [];

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "scoring-while-listing");
  ta = await course.member("Tess Assistant", "ta");
  // Students who answer every question a person scores, and submit.
  for (const name of ["Sam", "Sue", "Sid"]) {
    const s = await course.member(`${name} Scored`, "student");
    const { attempt } = (await s.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
    const row = await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attempt.id } });
    const { questions } = await quizVersion(server.ctx.db(), row.quizVersionId);
    const answers = [
      ...TEXT.map((q) => [q, { kind: "text", text: "An answer in words." }] as const),
      ...PARAMETER.map(
        (q) => [q, { kind: "parameter-task", params: (questions.get(q) as ParameterTask).reference }] as const,
      ),
    ];
    for (const [q, value] of answers)
      expect((await s.call("PUT", `/api/attempts/${attempt.id}/answers/${q}`, { version: 1, value })).status).toBe(200);
    expect((await s.call("POST", `/api/attempts/${attempt.id}/submit`)).status).toBe(200);
    attempts.push(attempt.id);
  }
});
afterAll(async () => {
  await server?.close();
});

describe("scoring and listing at once", () => {
  it("lists the attempts without an error while a TA saves scores in a row", async () => {
    const p = course.placementId;
    const failures: string[] = [];
    let listed = 0;
    let scoring = true;
    const refreshPage = async (attemptId: string) => {
      const replies = await Promise.all(
        [
          `/api/placements/${p}/attempts`,
          `/api/placements/${p}/accommodations`,
          `/api/placements/${p}/grading`,
          `/api/attempts/${attemptId}/review`,
        ].map(async (path) => [path, await ta.call("GET", path)] as const),
      );
      for (const [path, r] of replies) {
        if (path.endsWith("/attempts")) listed++;
        if (r.status !== 200) failures.push(`GET ${path}: ${r.status} ${JSON.stringify(r.body)}`);
      }
    };
    const readers = [0, 1, 2].map(async (i) => {
      while (scoring) await refreshPage(attempts[i % attempts.length]!);
    });
    for (const attemptId of attempts) {
      for (const [n, q] of [...TEXT, ...PARAMETER].entries()) {
        const saved = await ta.call("PUT", `/api/attempts/${attemptId}/scores/${q}`, {
          points: n * 5,
          feedback: `round ${n}`,
        });
        if (saved.status !== 200) failures.push(`PUT score ${q}: ${saved.status} ${JSON.stringify(saved.body)}`);
        // The page reloads what it shows after each save, as AttemptsSection's onChanged does.
        await refreshPage(attemptId);
      }
      const total = await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attemptId } });
      expect(total.score).not.toBeNull();
    }
    scoring = false;
    await Promise.all(readers);
    expect(listed).toBeGreaterThan(13 * attempts.length);
    expect(failures).toEqual([]);
  });

  it("lists at once while another transaction holds an overdue attempt, and leaves that attempt to be submitted later", async () => {
    const p = course.placementId;
    const late = await course.member("Lou Late", "student");
    const { attempt } = (await late.call<AttemptView>("POST", `/api/placements/${p}/attempts`)).body;
    await server.ctx.db().attempt.update({
      where: { id: attempt.id },
      data: { deadlineAt: new Date(Date.now() - 60_000) },
    });
    // Another transaction holds the attempt's row (a submit, a slow grader's transaction) for longer than a
    // Prisma transaction may last (5 s).
    const holder = new pg.Client({ connectionString: inject("databaseUrl") });
    await holder.connect();
    await holder.query("BEGIN");
    await holder.query(`SELECT 1 FROM "Attempt" WHERE id = $1::uuid FOR UPDATE`, [attempt.id]);
    try {
      const started = Date.now();
      const list = await ta.call<StaffAttemptList>("GET", `/api/placements/${p}/attempts`);
      const ms = Date.now() - started;
      console.info(`the list answered ${list.status} in ${ms} ms while an overdue attempt was held`);
      expect(list.status).toBe(200);
      expect(ms).toBeLessThan(2000);
      expect(list.body.attempts.find((a) => a.id === attempt.id)?.status).toBe("in_progress");
    } finally {
      await holder.query("ROLLBACK");
      await holder.end();
    }
    // Once free, the next read submits it as the deadline says.
    const after = await ta.call<StaffAttemptList>("GET", `/api/placements/${p}/attempts`);
    expect(after.body.attempts.find((a) => a.id === attempt.id)).toMatchObject({
      status: "submitted",
      submitReason: "deadline",
    });
  });
});
