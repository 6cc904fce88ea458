// What staff see of the grader for one placement: how many answers wait, are being graded or failed, the failed
// ones with their reasons (to retry), how long the last hour's answers took per phase, and whether any worker runs.
import type { GradingStatus, RetryResult } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { jobColumns, jobView } from "../quiz/score-views.ts";
import { workersAlive } from "./worker-registry.ts";

type Percentiles = { p50: number; p95: number; max: number };

/** Nearest-rank percentiles of a list of milliseconds. */
export function percentiles(values: readonly number[]): Percentiles {
  const sorted = [...values].sort((a, b) => a - b);
  const at = (p: number) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1))] ?? 0;
  return { p50: at(0.5), p95: at(0.95), max: sorted.at(-1) ?? 0 };
}

export async function gradingStatus(db: Db, placementId: string): Promise<GradingStatus> {
  const ofPlacement = { attempt: { resourceLinkId: placementId } };
  const [counts, recent, failed, alive] = await Promise.all([
    db.gradingJob.groupBy({
      by: ["status"],
      where: { ...ofPlacement, status: { in: ["queued", "running", "failed"] } },
      _count: true,
    }),
    db.gradingJob.findMany({
      where: { ...ofPlacement, status: "done", finishedAt: { gte: new Date(Date.now() - 3600_000) } },
      select: { timings: true },
    }),
    db.gradingJob.findMany({
      where: { ...ofPlacement, status: "failed", regradeId: null },
      orderBy: { finishedAt: "desc" },
      take: 200,
      select: {
        ...jobColumns,
        attemptId: true,
        questionId: true,
        attempt: { select: { user: { select: { id: true, displayName: true } } } },
      },
    }),
    workersAlive(db),
  ]);
  const count = (s: string) => counts.find((c) => c.status === s)?._count ?? 0;
  const phase = (name: string) =>
    recent.flatMap((r) => {
      const v = (r.timings as Record<string, unknown> | null)?.[name];
      return typeof v === "number" ? [v] : [];
    });
  return {
    queued: count("queued"),
    running: count("running"),
    failed: count("failed"),
    doneLastHour: recent.length,
    lastHour:
      recent.length === 0
        ? null
        : {
            total: percentiles(phase("total")),
            wait: percentiles(phase("wait")),
            render: percentiles(phase("render")),
            score: percentiles(phase("score")),
          },
    workersAlive: alive,
    failedJobs: failed.map((j) => ({
      job: jobView(j),
      attemptId: j.attemptId,
      questionId: j.questionId,
      student: j.attempt.user,
    })),
  };
}

/** Queues failed jobs again from their first try (a regrade's items wait for them again). */
export async function retryJobs(db: Db, where: { ids?: string[]; placementId?: string }): Promise<RetryResult> {
  return db.$transaction(async (tx) => {
    const jobs = await tx.gradingJob.findMany({
      where: {
        status: "failed",
        ...(where.ids && { id: { in: where.ids } }),
        ...(where.placementId && { attempt: { resourceLinkId: where.placementId } }),
      },
      select: { id: true, regradeId: true, attemptId: true, questionId: true },
    });
    if (jobs.length === 0) return { retried: 0 };
    await tx.gradingJob.updateMany({
      where: { id: { in: jobs.map((j) => j.id) }, status: "failed" },
      data: {
        status: "queued",
        tries: 0,
        runAfter: new Date(),
        lockedBy: null,
        leaseUntil: null,
        finishedAt: null,
      },
    });
    for (const j of jobs.filter((j) => j.regradeId)) {
      await tx.regradeItem.updateMany({
        where: { regradeId: j.regradeId!, attemptId: j.attemptId, questionId: j.questionId, status: "failed" },
        data: { status: "pending", reason: null },
      });
      await tx.regrade.updateMany({ where: { id: j.regradeId!, status: "ready" }, data: { status: "preparing" } });
    }
    return { retried: jobs.length };
  });
}
