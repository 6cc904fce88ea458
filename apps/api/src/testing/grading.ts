// Helpers for tests of the automatic grader: a worker in this process on the test server's database with a real
// headless renderer (Debian's Chromium), students who submit the paper quiz's parameter tasks with answers of the
// test's choosing, and waiting for the queue.
import type { AttemptView, ParameterTask, RenderParams, StudentParameterTask } from "@volumevisual/quiz-schema";
import { expect } from "vitest";
import { createGradingRenderer, type PoolRenderer } from "../grading/render-pool-renderer.ts";
import { startGradingWorker, type GradingWorker } from "../grading/worker.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import type { TestCourse } from "./course.ts";
import type { TestServer } from "./test-server.ts";
import { waitFor } from "./wait.ts";

export { waitFor };

export interface TestWorker extends GradingWorker {
  renderer: PoolRenderer;
  close(): Promise<void>;
}

export function startTestWorker(
  server: TestServer,
  options: {
    id?: string;
    size?: number;
    timeoutMs?: number;
    datasetsRoot?: string;
    leaseMs?: number;
    maxRetryMs?: number;
  } = {},
): TestWorker {
  const size = options.size ?? 128;
  const renderer = createGradingRenderer({
    size,
    timeoutMs: options.timeoutMs ?? 120_000,
    datasetsRoot: options.datasetsRoot,
  });
  const worker = startGradingWorker({
    db: server.ctx.db(),
    log: server.ctx.log,
    renderer,
    workerId: options.id ?? "test-worker",
    size,
    leaseMs: options.leaseMs ?? 30_000,
    batch: 10,
    pollMs: 100,
    retry: { baseMs: 100, maxMs: options.maxRetryMs ?? 400 },
  });
  return Object.assign(worker, {
    renderer,
    async close() {
      await worker.stop();
      await renderer.close();
    },
  });
}

export type Answerer = (task: ParameterTask) => RenderParams | null;
export const referenceAnswer: Answerer = (t) => t.reference;
export const initialAnswer: Answerer = (t) => t.scene.initial;

/** A student who starts the placement's quiz, answers its parameter tasks with `answer` (null: none) and submits. */
export async function submitTasks(
  server: TestServer,
  course: TestCourse,
  name: string,
  answer: Answerer,
): Promise<{ attemptId: string; userId: string; client: Awaited<ReturnType<TestCourse["member"]>> }> {
  const s = await course.member(name, "student");
  const { attempt, quiz } = (await s.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`)).body;
  const authoring = await quizVersion(
    server.ctx.db(),
    (await server.ctx.db().attempt.findUniqueOrThrow({ where: { id: attempt.id } })).quizVersionId,
  );
  for (const q of quiz.questions.filter((q): q is StudentParameterTask => q.kind === "parameter-task")) {
    const params = answer(authoring.questions.get(q.id) as ParameterTask);
    if (!params) continue;
    const saved = await s.call("PUT", `/api/attempts/${attempt.id}/answers/${q.id}`, {
      version: 1,
      value: { kind: "parameter-task", params },
    });
    expect(saved.status, JSON.stringify(saved.body)).toBe(200);
  }
  expect((await s.call("POST", `/api/attempts/${attempt.id}/submit`)).status).toBe(200);
  return { attemptId: attempt.id, userId: s.userId, client: s };
}

export const PARAMETER_TASKS = ["q6", "q8", "q10", "q12", "q14", "q18", "q20"];

/** Waits until no job of these attempts is queued or running. */
export function queueSettled(server: TestServer, attemptIds: string[], timeoutMs = 120_000) {
  return waitFor(
    "the grading queue to settle",
    async () =>
      (await server.ctx.db().gradingJob.count({
        where: { attemptId: { in: attemptIds }, status: { in: ["queued", "running"] } },
      })) === 0,
    timeoutMs,
  );
}
