// How a grading job ends, in one transaction that first checks this worker still holds the job (lease-queue.ts
// `lockHeld`): a worker whose lease ran out writes nothing, so no answer is graded twice.
//   graded: the images are stored (content-addressed, outside the transaction: the same bytes are the same row);
//     a submitted answer's score is written with its history, unless a person has scored it (then only the images
//     are added); a regrade's answer gets its preview item instead.
//   failed: retried after a backoff while tries are left and a retry can help; otherwise the job is `failed` with its
//     reason and the question stays for a person.
import type { Db } from "../db/client.ts";
import { prismaExecutor, lockHeld, releaseForRetry, backoffMs, type BackoffPolicy } from "../jobs/lease-queue.ts";
import { lockAttempt, refreshTotal, writeScore, type Tx } from "../quiz/grading.ts";
import type { StoredImages } from "../quiz/score-views.ts";
import { GRADING_QUEUE } from "./jobs.ts";
import { canRetry, type GradingFailure } from "./failures.ts";
import type { GradedAnswer, Png } from "./grade-answer.ts";

export interface HeldJob {
  id: string;
  attemptId: string;
  questionId: string;
  answerVersion: number;
  regradeId: string | null;
  tries: number;
  maxTries: number;
}

export type Timings = Record<string, number>;

export async function storeImages(db: Db, images: readonly Png[]): Promise<void> {
  const unique = [...new Map(images.map((i) => [i.hash, i])).values()];
  await db.gradingImage.createMany({
    data: unique.map((i) => ({ hash: i.hash, png: Buffer.from(i.bytes), width: i.width, height: i.height })),
    skipDuplicates: true,
  });
}

export function storedImages(g: GradedAnswer): StoredImages {
  return {
    mode: g.images.mode,
    width: g.images.student.width,
    height: g.images.student.height,
    similarity: g.images.similarity,
    student: g.images.student.hash,
    reference: g.images.reference.hash,
    difference: g.images.difference.hash,
  };
}

async function held(tx: Tx, job: HeldJob, worker: string): Promise<boolean> {
  return (await lockHeld(prismaExecutor(tx), GRADING_QUEUE, [job.id], worker)).length === 1;
}

/** Records a graded answer. Returns false when the job was no longer this worker's (its lease ran out). */
export async function finishGraded(
  db: Db,
  job: HeldJob,
  worker: string,
  graded: GradedAnswer,
  timings: Timings,
): Promise<boolean> {
  await storeImages(db, [graded.images.student, graded.images.reference, graded.images.difference]);
  const images = storedImages(graded);
  return db.$transaction(async (tx) => {
    if (!(await held(tx, job, worker))) return false;
    await tx.gradingJob.update({
      where: { id: job.id },
      data: {
        status: "done",
        lockedBy: null,
        leaseUntil: null,
        finishedAt: new Date(),
        reason: null,
        detail: null,
        timings,
      },
    });
    if (job.regradeId) {
      await tx.regradeItem.update({
        where: {
          regradeId_attemptId_questionId: {
            regradeId: job.regradeId,
            attemptId: job.attemptId,
            questionId: job.questionId,
          },
        },
        data: {
          status: "ready",
          newPoints: graded.points,
          result: {
            status: graded.status,
            points: graded.points,
            criteria: graded.criteria,
            feedback: graded.feedback,
            images,
          },
          reason: null,
        },
      });
      await markRegradeReady(tx, job.regradeId);
      return true;
    }
    await lockAttempt(tx, job.attemptId);
    const current = await tx.questionScore.findUnique({
      where: { attemptId_questionId: { attemptId: job.attemptId, questionId: job.questionId } },
      select: { source: true, maxPoints: true },
    });
    if (!current) return true; // the attempt was deleted meanwhile
    if (current.source === "staff") {
      // A person's score stands; their answer still gets the grader's images.
      await tx.questionScore.update({
        where: { attemptId_questionId: { attemptId: job.attemptId, questionId: job.questionId } },
        data: { images },
      });
      return true;
    }
    await writeScore(
      tx,
      { attemptId: job.attemptId, questionId: job.questionId, maxPoints: current.maxPoints },
      {
        status: graded.status,
        // A question waiting for review shows the grader's part, but the attempt's total waits for the person.
        points: graded.points,
        source: "grader",
        criteria: graded.criteria,
        feedback: graded.feedback,
        answerVersion: job.answerVersion,
        gradedById: null,
        images,
      },
      { source: "grader", reason: graded.feedback },
    );
    await refreshTotal(tx, job.attemptId);
    return true;
  });
}

/** A regrade is ready to apply once no item waits for the grader. */
export async function markRegradeReady(tx: Tx, regradeId: string): Promise<void> {
  const waiting = await tx.regradeItem.count({ where: { regradeId, status: "pending" } });
  if (waiting === 0)
    await tx.regrade.updateMany({ where: { id: regradeId, status: "preparing" }, data: { status: "ready" } });
}

export interface FailureOutcome {
  /** True: released for another try; false: the job failed for good. */
  retried: boolean;
  held: boolean;
}

/** Records a failed try: a retry later where it can help and tries are left, else the job's end. */
export async function finishFailed(
  db: Db,
  job: HeldJob,
  worker: string,
  failure: GradingFailure,
  retry: BackoffPolicy,
  timings: Timings,
): Promise<FailureOutcome> {
  const detail = failure.message.slice(0, 1000);
  return db.$transaction(async (tx) => {
    if (!(await held(tx, job, worker))) return { retried: false, held: false };
    if (canRetry(failure.reason) && job.tries < job.maxTries) {
      await releaseForRetry(prismaExecutor(tx), GRADING_QUEUE, [job.id], worker, {
        delayMs: backoffMs(job.tries, retry),
        error: detail,
      });
      await tx.gradingJob.update({ where: { id: job.id }, data: { reason: failure.reason, timings } });
      return { retried: true, held: true };
    }
    await tx.gradingJob.update({
      where: { id: job.id },
      data: {
        status: "failed",
        lockedBy: null,
        leaseUntil: null,
        finishedAt: new Date(),
        reason: failure.reason,
        detail,
        timings,
      },
    });
    if (job.regradeId) await failRegradeItem(tx, job.regradeId, job, `${failure.reason}: ${detail}`);
    return { retried: false, held: true };
  });
}

export async function failRegradeItem(
  tx: Tx,
  regradeId: string,
  item: { attemptId: string; questionId: string },
  reason: string,
): Promise<void> {
  await tx.regradeItem.update({
    where: { regradeId_attemptId_questionId: { regradeId, attemptId: item.attemptId, questionId: item.questionId } },
    data: { status: "failed", reason: reason.slice(0, 1000) },
  });
  await markRegradeReady(tx, regradeId);
}
