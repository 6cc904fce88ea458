// The grading worker's part of question tests (grading/worker.ts calls `questionTestRound` when no grading job is
// due): claim one test, keep its lease alive, grade its answers (run-test.ts) telling `done`/`total` as it goes,
// and write the result. Between two answers the worker grades every student's answer that has come due since
// (`gradeFirst`), so a test never keeps a student waiting for more than one render.
import { ParameterTaskSchema } from "@volumevisual/quiz-schema";
import type pg from "pg";
import type { Db } from "../../db/client.ts";
import { canRetry, failureOf } from "../../grading/failures.ts";
import type { GradingRenderer, ReferenceCache } from "../../grading/grade-answer.ts";
import {
  backoffMs,
  claim,
  endExhausted,
  lockHeld,
  prismaExecutor,
  releaseForRetry,
  releaseUntried,
  renewLease,
  type BackoffPolicy,
} from "../../jobs/lease-queue.ts";
import type { Logger } from "../../logger.ts";
import { pastAnswers } from "./past-answers.ts";
import { QUESTION_TEST_QUEUE } from "./queue.ts";
import { runPastAnswers, runValidity, type TestRun } from "./run-test.ts";

export interface QuestionTestStepOptions {
  db: Db;
  pool: pg.Pool;
  log: Logger;
  renderer: GradingRenderer;
  references: ReferenceCache;
  size: number;
  workerId: string;
  leaseMs: number;
  retry: BackoffPolicy;
  stopping: () => boolean;
  /** Grades students' answers that are due now, before the test goes on. */
  gradeFirst: () => Promise<void>;
}

class Stopped extends Error {}

/** One round: runs at most one test; returns how many it ended (0 when none was due). */
export function questionTestRound(o: QuestionTestStepOptions): () => Promise<number> {
  const Q = QUESTION_TEST_QUEUE;
  return async () => {
    if (o.stopping()) return 0;
    const ended = await endExhausted(o.pool, Q);
    const [claimed] = await claim(o.pool, Q, o.workerId, { leaseMs: o.leaseMs, limit: 1 });
    if (!claimed) return ended.length;
    const heartbeat = setInterval(
      () => {
        renewLease(o.pool, Q, [claimed.id], o.workerId, o.leaseMs).catch((err: unknown) =>
          o.log.warn({ err }, "could not renew a question test's lease; another worker may take it"),
        );
      },
      Math.max(250, Math.floor(o.leaseMs / 3)),
    );
    const started = performance.now();
    const test = await o.db.questionTest.findUniqueOrThrow({
      where: { id: claimed.id },
      select: { id: true, kind: true, question: true, courseId: true, quizId: true, questionId: true, maxTries: true },
    });
    let outcome = "done";
    try {
      const task = ParameterTaskSchema.parse(test.question);
      const run: TestRun = {
        renderer: o.renderer,
        references: o.references,
        size: o.size,
        progress: async (done, total) => {
          await o.pool.query(
            `UPDATE "QuestionTest" SET done = $1, total = $2 WHERE id = $3 AND "lockedBy" = $4 AND status = 'running'`,
            [done, total, test.id, o.workerId],
          );
          await o.gradeFirst();
          if (o.stopping() && done < total) throw new Stopped();
        },
      };
      let result;
      if (test.kind === "validity") result = await runValidity(task, run);
      else {
        const answers = await pastAnswers(o.db, test, task);
        await run.progress(0, answers.length);
        result = await runPastAnswers(answers, run);
      }
      const ok = await o.db.$transaction(async (tx) => {
        if ((await lockHeld(prismaExecutor(tx), Q, [test.id], o.workerId)).length === 0) return false;
        await tx.questionTest.update({
          where: { id: test.id },
          data: {
            status: "done",
            result,
            done: result.rows.length,
            total: result.rows.length,
            detail: null,
            finishedAt: new Date(),
            lockedBy: null,
            leaseUntil: null,
          },
        });
        return true;
      });
      if (!ok) outcome = "lost";
    } catch (err) {
      if (err instanceof Stopped) {
        outcome = "stopped";
        await releaseUntried(o.pool, Q, [test.id], o.workerId);
      } else {
        const failure = failureOf(err);
        if (failure.reason === "internal") o.log.error({ err, test: test.id }, "a question test failed unexpectedly");
        const message = `${failure.reason}: ${failure.message}`;
        outcome = await o.db.$transaction(async (tx) => {
          const ex = prismaExecutor(tx);
          if (canRetry(failure.reason) && claimed.tries < test.maxTries) {
            const delayMs = backoffMs(claimed.tries, o.retry);
            return (await releaseForRetry(ex, Q, [test.id], o.workerId, { delayMs, error: message })).length > 0
              ? "retry"
              : "lost";
          }
          if ((await lockHeld(ex, Q, [test.id], o.workerId)).length === 0) return "lost";
          await tx.questionTest.update({
            where: { id: test.id },
            data: {
              status: "failed",
              detail: message.slice(0, 1000),
              finishedAt: new Date(),
              lockedBy: null,
              leaseUntil: null,
            },
          });
          return "failed";
        });
      }
    } finally {
      clearInterval(heartbeat);
    }
    o.log.info(
      {
        test: test.id,
        kind: test.kind,
        quiz: test.quizId,
        question: test.questionId,
        worker: o.workerId,
        outcome,
        try: claimed.tries,
        ms: Math.round(performance.now() - started),
      },
      "question test",
    );
    return 1;
  };
}
