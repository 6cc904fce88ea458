// The answer key and a retake: the shipped quiz allows 2 attempts and reveals its answers. Releasing attempt 1 must
// not show the correct options or explanations while attempt 2 can still be taken; by default they appear after the
// due date, or, without one, after the last attempt; a placement can say never or after the last attempt, and a
// quiz that says it never reveals keeps its key whatever the placement says.
import type { AttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
});
afterAll(async () => {
  await server?.close();
});

/** An attempt with q2 answered, submitted, every question scored by hand, and released. */
async function releasedAttempt(course: TestCourse, student: Client): Promise<string> {
  const start = await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
  const id = start.body.attempt.id;
  await student.call("PUT", `/api/attempts/${id}/answers/q2`, {
    version: 1,
    value: { kind: "single-choice", optionId: "a" },
  });
  await student.call("POST", `/api/attempts/${id}/submit`);
  const review = await course.instructor.call<{ scores: { questionId: string; status: string }[] }>(
    "GET",
    `/api/attempts/${id}/review`,
  );
  for (const s of review.body.scores.filter((x) => x.status !== "graded"))
    await course.instructor.call("PUT", `/api/attempts/${id}/scores/${s.questionId}`, { points: 0 });
  const released = await course.instructor.call<{ released: string[] }>("POST", `/api/attempts/${id}/release`);
  expect(released.body.released).toEqual([id]);
  return id;
}

async function keyOf(student: Client, attemptId: string) {
  const view = await student.call<AttemptView>("GET", `/api/attempts/${attemptId}`);
  expect(view.body.results).not.toBeNull();
  const q2 = view.body.results!.questions.find((q) => q.questionId === "q2")!;
  return { correct: q2.correctOptionIds ?? null, explanation: q2.explanation ?? null };
}

const hidden = { correct: null, explanation: null };

describe("the answer key after release", () => {
  it("stays hidden while an attempt remains, and shows after the last one (no due date: the default)", async () => {
    const course = await testCourse(server, "reveal-default");
    const placement = await course.instructor.call<{ settings: { revealAnswers: string } }>(
      "GET",
      `/api/placements/${course.placementId}`,
    );
    expect(placement.body.settings.revealAnswers).toBe("after_due_date");
    const student = await course.member("Retaker", "student");
    const first = await releasedAttempt(course, student);
    expect(await keyOf(student, first)).toEqual(hidden);
    // Starting attempt 2 does not change that, and neither does its release while it runs.
    const second = await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
    expect(await keyOf(student, first)).toEqual(hidden);
    await student.call("POST", `/api/attempts/${second.body.attempt.id}/submit`);
    const key = await keyOf(student, first);
    expect(key.correct).toEqual(["c"]);
    expect(key.explanation).toEqual(expect.any(String));
  });

  it("shows after the due date, even with attempts left, and never before it", async () => {
    const course = await testCourse(server, "reveal-due");
    const student = await course.member("Early", "student");
    const due = new Date(Date.now() + 3_600_000).toISOString();
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, { dueAt: due });
    const first = await releasedAttempt(course, student);
    expect(await keyOf(student, first)).toEqual(hidden);
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
      dueAt: new Date(Date.now() - 1000).toISOString(),
    });
    expect((await keyOf(student, first)).correct).toEqual(["c"]);
  });

  it("follows the placement's choice: never, or after the last attempt", async () => {
    const course = await testCourse(server, "reveal-choice");
    const student = await course.member("Chooser", "student");
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, {
      attemptsAllowed: 1,
      dueAt: new Date(Date.now() + 3_600_000).toISOString(),
      revealAnswers: "after_last_attempt",
    });
    const only = await releasedAttempt(course, student);
    expect((await keyOf(student, only)).correct).toEqual(["c"]);
    await course.instructor.call("PUT", `/api/placements/${course.placementId}/settings`, { revealAnswers: "never" });
    expect(await keyOf(student, only)).toEqual(hidden);
    // Staff always see it.
    const staff = await course.instructor.call<AttemptView>("GET", `/api/attempts/${only}`);
    expect(staff.body.results?.questions.find((q) => q.questionId === "q2")?.correctOptionIds).toEqual(["c"]);
  });
});
