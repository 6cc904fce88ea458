// The TA grading dashboard's overview of one placement: every student (from the LMS roster and from attempts) by
// every question with each answer's grading state and points, progress per question, who may release, and the
// replies of per-question release and of the course's TA release permission. The API serializes through these and
// the web app parses with them (apps/api/src/dashboard/, apps/web/src/grading/overview/).
import { z } from "zod";
import { QuestionIdSchema } from "../quiz/ids.ts";
import { ReleaseResultSchema } from "./placement.ts";

const instant = z.iso.datetime();

/**
 * One answer's place in grading (docs/grading.md "The grading overview"): `grader` scored by the automatic grader
 * and nobody has looked; `needs_review` a person must score it (a manual criterion, or a pending text answer);
 * `staff` scored by a person; `reviewed` a person accepted the grader's score; `auto` a choice question scored at
 * submit; `queued` waiting for the grader; `failed` the grader's latest job failed; `not_answered` no answer saved.
 */
export const OverviewCellStateSchema = z.enum([
  "grader",
  "needs_review",
  "staff",
  "reviewed",
  "auto",
  "queued",
  "failed",
  "not_answered",
]);
export type OverviewCellState = z.infer<typeof OverviewCellStateSchema>;

/** States that need no person's look: they count as reviewed in the progress per question. */
export const REVIEWED_STATES: readonly OverviewCellState[] = ["staff", "reviewed", "auto", "not_answered"];

export const OverviewCellSchema = z.object({
  questionId: QuestionIdSchema,
  state: OverviewCellStateSchema,
  points: z.number().nullable(),
  maxPoints: z.number(),
  /** The student sees this question's score: released on its own, or with the whole attempt. */
  released: z.boolean(),
});
export type OverviewCell = z.output<typeof OverviewCellSchema>;

export const OverviewStudentSchema = z.object({
  /** Stable key of the row: the user's id, or (anonymous, or never launched) the alias. */
  key: z.string(),
  /** Null when names are hidden (anonymous grading) or the roster member never opened the tool. */
  userId: z.uuid().nullable(),
  /** The student's name, or their alias when names are hidden. */
  name: z.string(),
  alias: z.string(),
  /** `not_started`: on the roster, no attempt; `in_progress`: no submitted attempt yet; `submitted`: a row of cells. */
  progress: z.enum(["not_started", "in_progress", "submitted"]),
  /** The latest submitted attempt, the one the row shows. */
  attempt: z
    .object({
      id: z.uuid(),
      number: z.number().int(),
      submittedAt: instant.nullable(),
      releasedAt: instant.nullable(),
      /** The total once every question is graded, else null. */
      score: z.number().nullable(),
      maxScore: z.number(),
    })
    .nullable(),
  /** How many attempts the student has (any state), and whether one is running now. */
  attempts: z.number().int(),
  running: z.boolean(),
  /** Sum of the points given so far in the shown attempt. */
  points: z.number(),
  cells: z.array(OverviewCellSchema),
});
export type OverviewStudent = z.output<typeof OverviewStudentSchema>;

export const OverviewQuestionSchema = z.object({
  id: QuestionIdSchema,
  /** 1-based position in the quiz. */
  number: z.number().int(),
  kind: z.enum(["single-choice", "multiple-choice", "text", "parameter-task"]),
  maxPoints: z.number(),
  /** Shown attempts whose answer to this question counts as reviewed (REVIEWED_STATES), of `total`. */
  reviewed: z.number().int(),
  total: z.number().int(),
  needsReview: z.number().int(),
  failed: z.number().int(),
  /** Shown attempts whose score of this question the student sees. */
  released: z.number().int(),
  /** Scores of this question a release would show now (graded, submitted, not yet released), in all attempts. */
  releasable: z.number().int(),
});
export type OverviewQuestion = z.output<typeof OverviewQuestionSchema>;

export const ReleasePermissionSchema = z.object({
  /** Whether the caller may release (instructors always; TAs when the course lets them). */
  allowed: z.boolean(),
  /** Why not, in words, when not allowed. */
  reason: z.string().nullable(),
  taCanRelease: z.boolean(),
});
export type ReleasePermission = z.output<typeof ReleasePermissionSchema>;

export const GradingOverviewSchema = z.object({
  placement: z.object({ id: z.uuid(), title: z.string(), quizTitle: z.string(), maxScore: z.number() }),
  questions: z.array(OverviewQuestionSchema),
  students: z.array(OverviewStudentSchema),
  names: z.object({
    /** The placement's anonymous grading setting. */
    anonymousGrading: z.boolean(),
    /** This reply shows aliases instead of names. */
    hidden: z.boolean(),
    /** The caller may switch between names and aliases (instructors). */
    canToggle: z.boolean(),
  }),
  release: ReleasePermissionSchema,
  /** How grades reach the LMS: AGS (the grade-delivery panel), an LMS without AGS (the gradebook CSV), or none. */
  gradePassback: z.enum(["ags", "no_ags", "no_lms"]),
  /** Students per row state, and cells per state over the shown attempts. */
  counts: z.object({
    students: z.number().int(),
    notStarted: z.number().int(),
    inProgress: z.number().int(),
    submitted: z.number().int(),
    cells: z.record(OverviewCellStateSchema, z.number().int()),
  }),
});
export type GradingOverview = z.output<typeof GradingOverviewSchema>;

export const GradingOverviewQuerySchema = z.object({
  /** Instructors under anonymous grading: `hide` shows aliases (names otherwise). */
  names: z.enum(["show", "hide"]).optional(),
});

/** Who released and when: the release's audit, in its reply (and in the server's log). */
export const ReleaseAuditSchema = z.object({
  by: z.object({ id: z.uuid(), displayName: z.string() }),
  at: instant,
});

/** POST /placements/:id/release and /attempts/:id/release: the attempts released, and who did it when. */
export const ReleaseReplySchema = ReleaseResultSchema.extend(ReleaseAuditSchema.shape);
export type ReleaseReply = z.output<typeof ReleaseReplySchema>;

export const QuestionReleaseResultSchema = ReleaseAuditSchema.extend({
  questionId: QuestionIdSchema,
  /** Scores of this question newly shown to their students. */
  released: z.number().int(),
  /** Scores of submitted attempts not released since they are not graded yet. */
  notGraded: z.number().int(),
  /** Attempts released as a whole because every question of theirs is now released (their totals go to the LMS). */
  attemptsReleased: z.array(z.uuid()),
});
export type QuestionReleaseResult = z.output<typeof QuestionReleaseResultSchema>;

export const TaReleaseSettingSchema = z.object({ taCanRelease: z.boolean() });
export type TaReleaseSetting = z.output<typeof TaReleaseSettingSchema>;
