// Deadlines are the server's rule: time limit + extra time, capped by the due date, recomputed for running
// attempts when settings or accommodations change, and an attempt past it is submitted by the server (lazily on
// access, and by the sweep).
import type { Accommodation, AttemptSummary, AttemptView, Placement } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { submitOverdue } from "./submit.ts";

let server: TestServer;
let course: TestCourse;
const minutes = (n: number) => n * 60_000;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "deadlines");
});
afterAll(async () => {
  await server?.close();
});

const settings = (body: unknown) =>
  course.instructor.call<Placement>("PUT", `/api/placements/${course.placementId}/settings`, body);
const start = async (c: Client) =>
  (await c.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
/** Moves an attempt's start into the past, as if it had been running that long. */
async function age(attemptId: string, by: number) {
  const a = await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attemptId } });
  await server.ctx
    .db()
    .attempt.update({ where: { id: attemptId }, data: { startedAt: new Date(a.startedAt.getTime() - by) } });
}
const deadlineOf = async (c: Client, id: string) =>
  (await c.call<AttemptView>("GET", `/api/attempts/${id}`)).body.attempt.deadlineAt;

describe("deadlines", () => {
  it("set the deadline from the time limit, and apply changed settings to running attempts", async () => {
    expect((await settings({ timeLimitMinutes: 60 })).body.settings).toMatchObject({ timeLimitMinutes: 60 });
    const ann = await course.member("Ann", "student");
    const { attempt } = await start(ann);
    const startedAt = Date.parse(attempt.startedAt);
    expect(Date.parse(attempt.deadlineAt ?? "")).toBe(startedAt + minutes(60));

    await settings({ timeLimitMinutes: 90 });
    expect(Date.parse((await deadlineOf(ann, attempt.id)) ?? "")).toBe(startedAt + minutes(90));

    const due = new Date(startedAt + minutes(20)).toISOString();
    await settings({ timeLimitMinutes: 90, dueAt: due });
    expect(await deadlineOf(ann, attempt.id)).toBe(due);

    await settings({ timeLimitMinutes: null, dueAt: null });
    expect(await deadlineOf(ann, attempt.id)).toBeNull();
  });

  it("give one student extra time, on a running attempt too, still capped by the due date", async () => {
    await settings({ timeLimitMinutes: 30 });
    const ben = await course.member("Ben", "student");
    const cat = await course.member("Cat", "student");
    const b = (await start(ben)).attempt;
    const c = (await start(cat)).attempt;
    const put = await course.instructor.call<Accommodation>(
      "PUT",
      `/api/placements/${course.placementId}/accommodations/${ben.userId}`,
      { extraTimeMinutes: 15, note: "Testing accommodation" },
    );
    expect(put.status).toBe(200);
    expect(put.body).toMatchObject({ displayName: "Ben", extraTimeMinutes: 15, extraAttempts: 0 });
    expect(Date.parse((await deadlineOf(ben, b.id)) ?? "")).toBe(Date.parse(b.startedAt) + minutes(45));
    expect(Date.parse((await deadlineOf(cat, c.id)) ?? "")).toBe(Date.parse(c.startedAt) + minutes(30));
    const placement = await ben.call<Placement>("GET", `/api/placements/${course.placementId}`);
    expect(placement.body.me).toMatchObject({ extraTimeMinutes: 15 });

    const due = new Date(Date.parse(b.startedAt) + minutes(40)).toISOString();
    await settings({ timeLimitMinutes: 30, dueAt: due });
    expect(await deadlineOf(ben, b.id)).toBe(due);

    const removed = await course.instructor.call(
      "DELETE",
      `/api/placements/${course.placementId}/accommodations/${ben.userId}`,
    );
    expect(removed.status).toBe(204);
    expect(Date.parse((await deadlineOf(ben, b.id)) ?? "")).toBe(Date.parse(b.startedAt) + minutes(30));
    await settings({ timeLimitMinutes: null, dueAt: null });
  });

  it("close an attempt past its deadline: saves are refused and the server submits it", async () => {
    await settings({ timeLimitMinutes: 10 });
    const dan = await course.member("Dan", "student");
    const { attempt } = await start(dan);
    expect(
      (
        await dan.call("PUT", `/api/attempts/${attempt.id}/answers/q2`, {
          version: 1,
          value: { kind: "single-choice", optionId: "c" },
        })
      ).status,
    ).toBe(200);
    await age(attempt.id, minutes(11));
    await settings({ timeLimitMinutes: 10 }); // recomputes running attempts' deadlines from their (aged) start
    const late = await dan.call("PUT", `/api/attempts/${attempt.id}/answers/q2`, {
      version: 2,
      value: { kind: "single-choice", optionId: "a" },
    });
    expect(late.status).toBe(409);
    expect(late.body).toMatchObject({ error: { code: "attempt_closed" } });
    const view = await dan.call<AttemptView>("GET", `/api/attempts/${attempt.id}`);
    expect(view.body.attempt).toMatchObject({ status: "submitted", submitReason: "deadline" });
    expect(view.body.answers.find((a) => a.questionId === "q2")).toMatchObject({ version: 1 });
    const score = await server.ctx.db().questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: attempt.id, questionId: "q2" } },
    });
    expect(score.points).toBe(100);
    await settings({});
  });

  it("accept a save sent just before the deadline (a few seconds of grace), and submit nobody-read attempts in the sweep", async () => {
    await settings({ timeLimitMinutes: 10 });
    const eli = await course.member("Eli", "student");
    const fox = await course.member("Fox", "student");
    const e = (await start(eli)).attempt;
    const f = (await start(fox)).attempt;
    await age(e.id, minutes(10) + 500); // just past the deadline: within the grace
    await age(f.id, minutes(10) + 60_000);
    await settings({ timeLimitMinutes: 10 });
    const inGrace = await eli.call("PUT", `/api/attempts/${e.id}/answers/q1`, {
      version: 1,
      value: { kind: "text", text: "just in time" },
    });
    expect(inGrace.status).toBe(200);

    expect(await submitOverdue(server.ctx.db(), {})).toBeGreaterThanOrEqual(1);
    const swept = await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: f.id } });
    expect(swept).toMatchObject({ status: "submitted", submitReason: "deadline" });
    expect((await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: e.id } })).status).toBe("in_progress");
    await settings({});
  });

  it("record the player's submit at the deadline (inside the grace) as the time running out, not as the student's", async () => {
    await settings({ timeLimitMinutes: 10 });
    const hal = await course.member("Hal", "student");
    const ivy = await course.member("Ivy", "student");
    const h = (await start(hal)).attempt;
    const i = (await start(ivy)).attempt;
    await age(h.id, minutes(10) + 500); // the player's timer reached zero half a second ago
    await settings({ timeLimitMinutes: 10 });
    const atZero = await hal.call<AttemptSummary>("POST", `/api/attempts/${h.id}/submit`);
    expect(atZero.body).toMatchObject({ status: "submitted", submitReason: "deadline" });
    const early = await ivy.call<AttemptSummary>("POST", `/api/attempts/${i.id}/submit`);
    expect(early.body).toMatchObject({ status: "submitted", submitReason: "student" });
    await settings({});
  });

  it("refuse to start after the due date", async () => {
    await settings({ dueAt: new Date(Date.now() - minutes(1)).toISOString() });
    const gil = await course.member("Gil", "student");
    const res = await gil.call("POST", `/api/placements/${course.placementId}/attempts`);
    expect(res.status).toBe(409);
    expect(res.body).toMatchObject({ error: { code: "past_due" } });
    await settings({});
  });

  it("are changed only by instructors, with every field validated", async () => {
    const ta = await course.member("Tia", "ta");
    expect(
      (await ta.call("PUT", `/api/placements/${course.placementId}/settings`, { timeLimitMinutes: 5 })).status,
    ).toBe(403);
    const bad = await settings({ timeLimitMinutes: 0, dueAt: "tomorrow" });
    expect(bad.status).toBe(400);
    expect(bad.body).toMatchObject({ error: { code: "invalid_request" } });
    const stranger = await course.member("Stu", "student");
    const other = await course.member("Other", "ta");
    const notStudent = await course.instructor.call(
      "PUT",
      `/api/placements/${course.placementId}/accommodations/${other.userId}`,
      {
        extraTimeMinutes: 5,
      },
    );
    expect(notStudent.status).toBe(404);
    expect(
      (
        await course.instructor.call("PUT", `/api/placements/${course.placementId}/accommodations/${stranger.userId}`, {
          extraTimeMinutes: 5,
        })
      ).status,
    ).toBe(200);
  });
});
