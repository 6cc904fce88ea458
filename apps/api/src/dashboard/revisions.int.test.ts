// Answer revisions through the real save route: every acknowledged save is one revision, read back in order with
// what it changed; a refused save (stale, or after the attempt closed) adds none; only staff read them.
import type { AnswerRevisionList, AttemptView, RenderParams, StudentParameterTask } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

let server: TestServer;
let course: TestCourse;
let student: Client;
let ta: Client;
let view: AttemptView;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "revisions");
  student = await course.member("Rita", "student");
  ta = await course.member("Theo", "ta");
  view = (await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
});
afterAll(async () => {
  await server?.close();
});

const revisionsOf = (who: Client, questionId: string) =>
  who.call<AnswerRevisionList>("GET", `/api/attempts/${view.attempt.id}/questions/${questionId}/revisions`);
const save = (questionId: string, version: number, value: unknown) =>
  student.call("PUT", `/api/attempts/${view.attempt.id}/answers/${questionId}`, { version, value });

describe("answer revisions", () => {
  it("reads back exactly the N saved versions of a text answer, in order, and no refused one", async () => {
    const texts = ["Trans", "Transfer func", "Transfer functions map", "Transfer functions map values", "Done."];
    for (const [i, text] of texts.entries()) expect((await save("q1", i + 1, { kind: "text", text })).status).toBe(200);
    // A stale save (another tab's older version) is refused and leaves no revision.
    const stale = await save("q1", 3, { kind: "text", text: "from an old tab" });
    expect([stale.status, (stale.body as { error: { code: string } }).error.code]).toEqual([409, "stale_version"]);

    const res = await revisionsOf(ta, "q1");
    expect(res.status).toBe(200);
    expect(res.body.revisions.map((r) => [r.version, r.value])).toEqual(
      texts.map((text, i) => [i + 1, { kind: "text", text }]),
    );
    expect(res.body.revisions.map((r) => r.changes.map((c) => c.detail))).toEqual([
      ["+5 characters (5 in all)"],
      ["+8 characters (13 in all)"],
      ["+9 characters (22 in all)"],
      ["+7 characters (29 in all)"],
      ["-24 characters (5 in all)"],
    ]);
    const saved = res.body.revisions.map((r) => Date.parse(r.savedAt));
    expect(saved).toEqual([...saved].sort((a, b) => a - b));
    expect(res.body.allAtOnce).toBeNull();
  });

  it("says which parameters each save of a parameter answer changed, and flags a single save", async () => {
    const q6 = view.quiz.questions.find((q): q is StudentParameterTask => q.id === "q6")!;
    const start: RenderParams = q6.scene.initial;
    const opacity = (o: number): RenderParams => ({
      ...start,
      transferFunction: {
        ...start.transferFunction,
        opacityNodes: start.transferFunction.opacityNodes.map((n, i) => (i === 0 ? { ...n, opacity: o } : n)),
      },
    });
    const first = start.transferFunction.opacityNodes[0]!.opacity === 0.5 ? 0.6 : 0.5;
    expect((await save("q6", 1, { kind: "parameter-task", params: opacity(first) })).status).toBe(200);
    const once = await revisionsOf(ta, "q6");
    expect(once.body.revisions.map((r) => r.changes)).toEqual([
      [
        {
          setting: "transferFunction.opacity",
          label: "Opacity transfer function",
          detail: `${start.transferFunction.opacityNodes.length} nodes, moved or changed`,
        },
      ],
    ]);
    expect(once.body.allAtOnce?.rule).toBe("single-save");
    expect((await save("q6", 2, { kind: "parameter-task", params: opacity(first) })).status).toBe(200);
    const twice = await revisionsOf(ta, "q6");
    expect(twice.body.revisions.map((r) => [r.version, r.changes.length])).toEqual([
      [1, 1],
      [2, 0],
    ]);
    expect(twice.body.allAtOnce).toBeNull();
  });

  it("adds no revision after the attempt is submitted, and shows revisions to staff only", async () => {
    expect((await student.call("POST", `/api/attempts/${view.attempt.id}/submit`)).status).toBe(200);
    const closed = await save("q1", 6, { kind: "text", text: "too late" });
    expect([closed.status, (closed.body as { error: { code: string } }).error.code]).toEqual([409, "attempt_closed"]);
    expect((await revisionsOf(course.instructor, "q1")).body.revisions.map((r) => r.version)).toEqual([1, 2, 3, 4, 5]);
    expect(await server.ctx.db().answerRevision.count({ where: { attemptId: view.attempt.id } })).toBe(7);
    expect((await revisionsOf(student, "q1")).status).toBe(403);
    expect((await revisionsOf(ta, "nope")).status).toBe(404);
  });
});
