// Grading workers announce themselves in Postgres (GradingWorker) and report every few seconds, so staff can see
// whether any worker is running when answers wait, and how many each has graded.
import { hostname } from "node:os";
import type { Db } from "../db/client.ts";
import type { WorkerTally } from "./worker.ts";

/** A worker not seen for this long is counted as gone. */
export const WORKER_SEEN_WITHIN_MS = 60_000;

export async function registerWorker(
  db: Db,
  workerId: string,
  tally: () => WorkerTally,
  everyMs = 10_000,
): Promise<{ stop(): Promise<void> }> {
  await db.gradingWorker.create({ data: { id: workerId, host: hostname(), pid: process.pid } });
  const report = (stopped = false) => {
    const t = tally();
    return db.gradingWorker.update({
      where: { id: workerId },
      data: {
        lastSeenAt: new Date(),
        jobsDone: t.done,
        jobsFailed: t.failed,
        ...(stopped && { stoppedAt: new Date() }),
      },
    });
  };
  const timer = setInterval(() => void report().catch(() => undefined), everyMs);
  timer.unref();
  return {
    async stop() {
      clearInterval(timer);
      await report(true).catch(() => undefined);
    },
  };
}

export async function workersAlive(db: Db): Promise<number> {
  return db.gradingWorker.count({
    where: { stoppedAt: null, lastSeenAt: { gte: new Date(Date.now() - WORKER_SEEN_WITHIN_MS) } },
  });
}
