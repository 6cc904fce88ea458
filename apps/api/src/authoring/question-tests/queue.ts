// "Test this question" and "Score past answers" wait in QuestionTest rows, a queue on jobs/lease-queue.ts like the
// grader's own (grading/jobs.ts), taken by the same grading workers. A worker takes a test only when no student's
// answer is due, and lets due answers go first between the answers of a test (worker-step.ts), so a test never
// delays students' grading.
import type { LeaseQueue } from "../../jobs/lease-queue.ts";

export const QUESTION_TEST_QUEUE: LeaseQueue = {
  name: "question-tests",
  table: `"QuestionTest"`,
  pending: `t.status IN ('queued', 'running')`,
  runAfter: `"runAfter"`,
  order: `t."runAfter", t."createdAt", t.id`,
  group: (t) => `${t}."groupKey"`,
  exclusiveGroups: false,
  claimSet: `status = 'running', "lockedAt" = now(), done = 0`,
  retrySet: `status = 'queued'`,
  errorColumn: `detail`,
  exhausted: `t.tries >= t."maxTries"`,
  exhaustSet: `status = 'failed', "finishedAt" = now(),
    detail = 'The grading worker stopped while running this test on each of its ' || t.tries || ' tries; run it again.'`,
};

/** Tests a course may have waiting at once: enough for several questions, too few to crowd the workers. */
export const MAX_PENDING_PER_COURSE = 10;
