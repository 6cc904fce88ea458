// The grader's queue: GradingJob rows on the lease queue of jobs/lease-queue.ts. A claim takes the oldest due job
// and more due jobs on the same data set (`groupKey`), so a worker uploads a volume once for many answers; jobs of
// submitted attempts (priority 0) go before a regrade's (priority 1). A job ends `done` (result written) or
// `failed` with a reason (failures.ts); a job whose worker died on its last try ends `failed` as `worker-lost`.
import type { ParameterTask } from "@volumevisual/quiz-schema";
import type { LeaseQueue } from "../jobs/lease-queue.ts";

export const GRADING_QUEUE: LeaseQueue = {
  name: "grading",
  table: `"GradingJob"`,
  pending: `t.status IN ('queued', 'running')`,
  runAfter: `"runAfter"`,
  order: `t.priority, t."runAfter", t."createdAt", t.id`,
  group: (t) => `${t}."groupKey"`,
  exclusiveGroups: false,
  claimSet: `status = 'running', "lockedAt" = now()`,
  retrySet: `status = 'queued'`,
  errorColumn: `detail`,
  exhausted: `t.tries >= t."maxTries"`,
  exhaustSet: `status = 'failed', reason = 'worker-lost', "finishedAt" = now(),
    detail = 'The grading worker stopped while grading this answer on each of its ' || t.tries || ' tries.'`,
};

/** The group a parameter answer's job belongs to: the data set (and variable) its renders need. */
export function gradingGroup(q: ParameterTask): string {
  const d = q.scene.dataset;
  return d.variable ? `${d.id}/${d.variable}` : d.id;
}

/** Submitted attempts' jobs have the column's default, 0. */
export const REGRADE_PRIORITY = 1;
