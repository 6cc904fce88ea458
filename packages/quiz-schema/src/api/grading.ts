// What instructors and TAs read and write about attempts: the full quiz with its keys, every answer, and scores.
import { z } from "zod";
import { AnswerRecordSchema } from "../quiz/answer.ts";
import { AttemptSummarySchema, CriterionResultSchema, GradedImagesSchema } from "../quiz/attempt.ts";
import { CriterionIdSchema, QuestionIdSchema } from "../quiz/ids.ts";
import { QuizSchema } from "../quiz/quiz.ts";
import { storableText } from "../text.ts";

/** `auto`: choice questions at submit (or an empty answer); `grader`: the automatic grader; `staff`: a person. */
export const ScoreSourceSchema = z.enum(["auto", "grader", "staff"]);
export type ScoreSource = z.infer<typeof ScoreSourceSchema>;

/**
 * `pending`: waiting for the grader or a person; `needs_review`: the grader has scored every automatic criterion
 * and a `manual` one waits for a person; `graded`: final.
 */
export const ScoreStatusSchema = z.enum(["pending", "needs_review", "graded"]);
export type ScoreStatus = z.infer<typeof ScoreStatusSchema>;

export const StudentRefSchema = z.object({ id: z.uuid(), displayName: z.string() });

/**
 * Why the automatic grader could not grade an answer. Retried with backoff: timeout, webgl-unavailable,
 * render-failed, worker-lost (the worker stopped mid-job too often), internal. Not retried, since another try
 * gives the same answer: shader-compile, dataset-missing, invalid-submission.
 */
export const GradingFailureReasonSchema = z.enum([
  "timeout",
  "webgl-unavailable",
  "shader-compile",
  "dataset-missing",
  "invalid-submission",
  "render-failed",
  "worker-lost",
  "internal",
]);
export type GradingFailureReason = z.infer<typeof GradingFailureReasonSchema>;

export const GradingJobStateSchema = z.enum(["queued", "running", "done", "failed"]);

/** The automatic grader's latest job for one answer, as staff see it. */
export const GradingJobViewSchema = z.object({
  id: z.uuid(),
  state: GradingJobStateSchema,
  reason: GradingFailureReasonSchema.nullable(),
  /** What went wrong, in words, for a failed job (or the last failed try of a queued one). */
  detail: z.string().nullable(),
  tries: z.number().int(),
  maxTries: z.number().int(),
  createdAt: z.iso.datetime(),
  finishedAt: z.iso.datetime().nullable(),
});
export type GradingJobView = z.output<typeof GradingJobViewSchema>;

export const QuestionScoreSchema = z.object({
  questionId: QuestionIdSchema,
  status: ScoreStatusSchema,
  points: z.number().nullable(),
  maxPoints: z.number(),
  source: ScoreSourceSchema.nullable(),
  /** The answer version the score is for; a later answer version cannot exist after submit. */
  answerVersion: z.number().int().nullable(),
  criteria: z.array(CriterionResultSchema),
  feedback: z.string(),
  gradedBy: z.object({ id: z.uuid(), displayName: z.string() }).nullable(),
  gradedAt: z.iso.datetime().nullable(),
  /** The grader's images of a parameter answer (staff always; students after release, in their results). */
  images: GradedImagesSchema.nullable(),
  /** The automatic grader's latest job for this answer; null for questions it does not grade. */
  job: GradingJobViewSchema.nullable(),
});
export type QuestionScore = z.output<typeof QuestionScoreSchema>;

/** One change of a question's score: who or what, when, from what to what, and why. */
export const ScoreChangeSchema = z.object({
  at: z.iso.datetime(),
  source: ScoreSourceSchema,
  by: z.object({ id: z.uuid(), displayName: z.string() }).nullable(),
  regradeId: z.uuid().nullable(),
  oldStatus: z.enum(["pending", "needs_review", "graded"]).nullable(),
  newStatus: z.enum(["pending", "needs_review", "graded"]),
  oldPoints: z.number().nullable(),
  newPoints: z.number().nullable(),
  reason: z.string(),
});
export type ScoreChange = z.output<typeof ScoreChangeSchema>;

export const ScoreHistorySchema = z.object({ changes: z.array(ScoreChangeSchema) });
export type ScoreHistory = z.output<typeof ScoreHistorySchema>;

const percentiles = z.object({ p50: z.number(), p95: z.number(), max: z.number() });

/** The grader's queue for one placement, for staff: what waits, runs and failed, and how long the last hour took. */
export const GradingStatusSchema = z.object({
  queued: z.number().int(),
  running: z.number().int(),
  failed: z.number().int(),
  doneLastHour: z.number().int(),
  /** Milliseconds per answer over the jobs done in the last hour, per phase; null when none. */
  lastHour: z
    .object({
      total: percentiles,
      wait: percentiles,
      render: percentiles,
      score: percentiles,
    })
    .nullable(),
  /** Grading workers seen in the last minute (on any placement). */
  workersAlive: z.number().int(),
  /** The newest 200 failed answers (`failed` counts them all). */
  failedJobs: z.array(
    z.object({
      job: GradingJobViewSchema,
      attemptId: z.uuid(),
      questionId: QuestionIdSchema,
      student: StudentRefSchema,
    }),
  ),
});
export type GradingStatus = z.output<typeof GradingStatusSchema>;

export const RetryResultSchema = z.object({ retried: z.number().int() });
export type RetryResult = z.output<typeof RetryResultSchema>;

/** Staff asking the grader to score answers again (not a student's regrade request, api/regrade-requests.ts). */
export const NewRegradeSchema = z.object({
  /** One question, or every question the grader can score again when left out. */
  questionId: QuestionIdSchema.optional(),
  /** Grade with the rubrics and keys of this quiz version; the quiz's current version when left out. */
  quizVersionId: z.uuid().optional(),
  reason: storableText(z.string().max(500)).default(""),
});
export type NewRegrade = z.output<typeof NewRegradeSchema>;

export const RegradeItemSchema = z.object({
  attemptId: z.uuid(),
  attemptNumber: z.number().int(),
  questionId: QuestionIdSchema,
  student: StudentRefSchema,
  state: z.enum(["pending", "ready", "failed"]),
  oldPoints: z.number().nullable(),
  oldSource: ScoreSourceSchema.nullable(),
  /** The new grading's points, and its status: `needs_review` while a manual criterion waits for a person. */
  newPoints: z.number().nullable(),
  newStatus: z.enum(["pending", "needs_review", "graded"]).nullable(),
  /** A person scored this question: a regrade shows what the rubric would give, and keeps the person's score. */
  kept: z.boolean(),
  changes: z.boolean(),
  /** Why the grader could not grade it (a `failed` item), and what went wrong in words. */
  failure: z.object({ reason: GradingFailureReasonSchema, detail: z.string() }).nullable(),
});
export type RegradeItem = z.output<typeof RegradeItemSchema>;

export const RegradeSchema = z.object({
  id: z.uuid(),
  placementId: z.uuid(),
  questionId: QuestionIdSchema.nullable(),
  quizVersionId: z.uuid(),
  reason: z.string(),
  state: z.enum(["preparing", "ready", "applied", "cancelled"]),
  createdAt: z.iso.datetime(),
  appliedAt: z.iso.datetime().nullable(),
  counts: z.object({
    total: z.number().int(),
    ready: z.number().int(),
    failed: z.number().int(),
    /** Answers whose score the regrade changes (kept ones excluded). */
    changes: z.number().int(),
    kept: z.number().int(),
  }),
  items: z.array(RegradeItemSchema),
});
export type Regrade = z.output<typeof RegradeSchema>;

export const RegradeListSchema = z.object({
  regrades: z.array(RegradeSchema.omit({ items: true })),
  /** Questions whose rubric or key in the quiz's current version differs from the version attempts were graded with. */
  rubricChanged: z.array(
    z.object({ questionId: QuestionIdSchema, attempts: z.number().int(), fromVersionIds: z.array(z.uuid()) }),
  ),
  currentVersionId: z.uuid(),
});
export type RegradeList = z.output<typeof RegradeListSchema>;

/** How many questions of a submitted attempt wait for the grader, for a person's review, or failed grading. */
export const QuestionCountsSchema = z.object({
  pending: z.number().int(),
  needsReview: z.number().int(),
  gradingFailed: z.number().int(),
});
export type QuestionCounts = z.output<typeof QuestionCountsSchema>;

export const StaffAttemptSchema = AttemptSummarySchema.extend({
  student: StudentRefSchema,
  questions: QuestionCountsSchema,
});
export type StaffAttempt = z.output<typeof StaffAttemptSchema>;

export const StaffAttemptListSchema = z.object({ attempts: z.array(StaffAttemptSchema) });
export type StaffAttemptList = z.output<typeof StaffAttemptListSchema>;

export const StaffAttemptViewSchema = z.object({
  attempt: StaffAttemptSchema,
  /** The quiz as this attempt got it: each parameter task with the attempt's variant applied. */
  quiz: QuizSchema,
  /** Per question with variants, the id of the one this attempt got (quiz/variant.ts chosenVariantId). */
  variants: z.record(z.string(), z.string()).default({}),
  answers: z.array(AnswerRecordSchema),
  scores: z.array(QuestionScoreSchema),
});
export type StaffAttemptView = z.output<typeof StaffAttemptViewSchema>;

/** A person's score for one question: a total, or points per rubric criterion (the total is then their sum). */
export const ScoreInputSchema = z
  .object({
    points: z.number().min(0).max(1000).optional(),
    criteria: z
      .array(
        z.object({
          id: CriterionIdSchema,
          points: z.number().min(0).max(1000),
          comment: storableText(z.string().max(2000)).default(""),
        }),
      )
      .max(30)
      .optional(),
    feedback: storableText(z.string().max(10_000)).default(""),
    /** Free points added (or, negative, taken) on top of the points or criteria; the total is clamped to 0..max. */
    adjustment: z.number().min(-1000).max(1000).optional(),
  })
  .refine((s) => s.points !== undefined || s.criteria !== undefined, "give points or criteria");
export type ScoreInput = z.output<typeof ScoreInputSchema>;
