// The grading worker: claims a batch of jobs on one data set, keeps their lease alive while it works, grades each
// answer (grade-answer.ts) and ends its job (finish-job.ts). Every job logs one line with its timings. Stopping
// finishes the job in hand and gives the rest of the batch back untried, so another worker takes them at once.
// When no job is due it runs an instructor's question test (authoring/question-tests/worker-step.ts), which lets
// jobs that come due go first.
import type { ParameterTask, RenderParams } from "@volumevisual/quiz-schema";
import { sql, type Db } from "../db/client.ts";
import {
  claim,
  endExhausted,
  releaseUntried,
  renewLease,
  startPoller,
  type BackoffPolicy,
  type Claimed,
} from "../jobs/lease-queue.ts";
import { questionTestRound } from "../authoring/question-tests/worker-step.ts";
import type { Logger } from "../logger.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { attemptQuestion } from "../quiz/attempt-questions.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { GradingFailure, failureOf } from "./failures.ts";
import { failRegradeItem, finishFailed, finishGraded, type HeldJob, type Timings } from "./finish-job.ts";
import { assertCourseDataset } from "./course-datasets.ts";
import { ReferenceCache, gradeAnswer, type GradingRenderer } from "./grade-answer.ts";
import { GRADING_QUEUE } from "./jobs.ts";

export interface GradingWorkerOptions {
  db: Db;
  log: Logger;
  renderer: GradingRenderer;
  workerId: string;
  /** Square render size of every image the grader compares and keeps. */
  size: number;
  leaseMs: number;
  /** Most jobs in one claim. */
  batch: number;
  pollMs: number;
  retry: BackoffPolicy;
}

export interface WorkerTally {
  done: number;
  failed: number;
  retried: number;
  lost: number;
}

export interface GradingWorker {
  wake(): void;
  /** Finishes the job in hand, gives the others back, and stops. */
  stop(): Promise<void>;
  readonly tally: WorkerTally;
}

const ms = (since: number) => Math.round(performance.now() - since);

export function startGradingWorker(o: GradingWorkerOptions): GradingWorker {
  const pool = sql(o.db);
  const references = new ReferenceCache();
  const tally: WorkerTally = { done: 0, failed: 0, retried: 0, lost: 0 };
  let stopping = false;

  async function loadJob(c: Claimed) {
    const job = await o.db.gradingJob.findUniqueOrThrow({
      where: { id: c.id },
      select: {
        id: true,
        attemptId: true,
        questionId: true,
        answerVersion: true,
        quizVersionId: true,
        regradeId: true,
        tries: true,
        maxTries: true,
        createdAt: true,
        runAfter: true,
        lockedAt: true,
      },
    });
    return job;
  }

  async function questionAndAnswer(job: {
    attemptId: string;
    questionId: string;
    quizVersionId: string;
  }): Promise<{ question: ParameterTask; params: RenderParams }> {
    const { questions } = await quizVersion(o.db, job.quizVersionId);
    const attempt = await o.db.attempt.findUnique({
      where: { id: job.attemptId },
      select: { seed: true, resourceLink: { select: { courseId: true } } },
    });
    if (!attempt) throw new GradingFailure("invalid-submission", "The attempt of this answer no longer exists.");
    // The attempt's variant: graded against its own reference and rubric, never the question's.
    const question = attemptQuestion(questions, job.questionId, attempt.seed);
    if (!question || question.kind !== "parameter-task")
      throw new GradingFailure("invalid-submission", `The quiz has no parameter task "${job.questionId}" to grade.`);
    const stored = await o.db.answer.findUnique({
      where: { attemptId_questionId: { attemptId: job.attemptId, questionId: job.questionId } },
    });
    if (!stored) throw new GradingFailure("invalid-submission", "No answer was saved for this question.");
    let value;
    try {
      value = storedAnswerValue(stored);
    } catch (err) {
      throw new GradingFailure("invalid-submission", `The saved answer cannot be read: ${String(err)}`);
    }
    if (value.kind !== "parameter-task")
      throw new GradingFailure("invalid-submission", `The saved answer is a ${value.kind} answer, not parameters.`);
    await assertCourseDataset(o.db, attempt.resourceLink.courseId, [
      question.scene.dataset.id,
      value.params.dataset.id,
    ]);
    return { question, params: value.params };
  }

  async function runJob(c: Claimed): Promise<void> {
    const started = performance.now();
    const job = await loadJob(c);
    const held: HeldJob = { ...job, tries: c.tries };
    const timings: Timings = { wait: Math.max(0, (job.lockedAt ?? new Date()).getTime() - job.runAfter.getTime()) };
    let outcome: string;
    let reason: string | null = null;
    try {
      const loadStarted = performance.now();
      const { question, params } = await questionAndAnswer(job);
      timings.load = ms(loadStarted);
      const graded = await gradeAnswer(question, params, { renderer: o.renderer, references, size: o.size });
      Object.assign(timings, {
        render: Math.round(graded.timings.render),
        score: Math.round(graded.timings.score),
        encode: Math.round(graded.timings.encode),
      });
      // The job keeps its times up to the result; the write of the result itself is only in the log line.
      timings.total = ms(started);
      const storeStarted = performance.now();
      const ok = await finishGraded(o.db, held, o.workerId, graded, timings);
      timings.store = ms(storeStarted);
      timings.all = ms(started);
      outcome = ok ? graded.status : "lost";
      if (ok) tally.done++;
      else tally.lost++;
    } catch (err) {
      const failure = failureOf(err);
      reason = failure.reason;
      if (failure.reason === "internal") o.log.error({ err, job: job.id }, "grading failed unexpectedly");
      timings.total = ms(started);
      const end = await finishFailed(o.db, held, o.workerId, failure, o.retry, timings);
      timings.all = ms(started);
      outcome = !end.held ? "lost" : end.retried ? "retry" : "failed";
      if (!end.held) tally.lost++;
      else if (end.retried) tally.retried++;
      else tally.failed++;
    }
    o.log.info(
      {
        job: job.id,
        attempt: job.attemptId,
        question: job.questionId,
        regrade: job.regradeId,
        worker: o.workerId,
        outcome,
        reason,
        try: c.tries,
        ms: timings,
      },
      "grading job",
    );
  }

  async function gradingRound(): Promise<number> {
    if (stopping) return 0;
    const ended = await endExhausted(pool, GRADING_QUEUE);
    if (ended.length > 0) await failExhaustedRegradeItems(ended);
    const claimed = await claim(pool, GRADING_QUEUE, o.workerId, { leaseMs: o.leaseMs, limit: o.batch });
    if (claimed.length === 0) return ended.length;
    let left = claimed.map((c) => c.id);
    const heartbeat = setInterval(
      () => {
        renewLease(pool, GRADING_QUEUE, left, o.workerId, o.leaseMs).catch((err: unknown) =>
          o.log.warn({ err }, "could not renew the grading lease; another worker may take these jobs"),
        );
      },
      Math.max(250, Math.floor(o.leaseMs / 3)),
    );
    try {
      for (const c of claimed) {
        if (stopping) break;
        await runJob(c);
        left = left.filter((id) => id !== c.id);
      }
    } finally {
      clearInterval(heartbeat);
      if (left.length > 0) await releaseUntried(pool, GRADING_QUEUE, left, o.workerId);
    }
    return claimed.length;
  }

  async function failExhaustedRegradeItems(ids: string[]) {
    const jobs = await o.db.gradingJob.findMany({
      where: { id: { in: ids }, regradeId: { not: null } },
      select: { regradeId: true, attemptId: true, questionId: true, detail: true },
    });
    for (const j of jobs)
      await o.db.$transaction((tx) => failRegradeItem(tx, j.regradeId!, j, `worker-lost: ${j.detail ?? ""}`));
  }

  const questionTests = questionTestRound({
    db: o.db,
    pool,
    log: o.log,
    renderer: o.renderer,
    references,
    size: o.size,
    workerId: o.workerId,
    leaseMs: o.leaseMs,
    retry: o.retry,
    stopping: () => stopping,
    gradeFirst: async () => {
      // Every answer due now first; the test goes on once none is left.
      while (!stopping && (await gradingRound()) > 0) continue;
    },
  });

  async function round(): Promise<number> {
    const graded = await gradingRound();
    return graded > 0 || stopping ? graded : questionTests();
  }

  const poller = startPoller({
    name: "grading",
    pollMs: o.pollMs,
    round,
    onError: (err) => o.log.error({ err }, "the grading worker failed a round; it will try again"),
  });
  return {
    wake: () => poller.wake(),
    tally,
    async stop() {
      stopping = true;
      await poller.stop();
    },
  };
}
