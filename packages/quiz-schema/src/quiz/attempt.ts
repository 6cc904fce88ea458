// Attempts and their results as the API returns them to the student who owns them. Scores and feedback appear
// only after release; until then `results` is null and `score` is null, whatever has been graded.
import { z } from "zod";
import { AnswerRecordSchema } from "./answer.ts";
import { CriterionIdSchema, OptionIdSchema, QuestionIdSchema } from "./ids.ts";
import { StudentQuizSchema } from "./project.ts";

export const AttemptStatusSchema = z.enum(["in_progress", "submitted"]);
export type AttemptStatus = z.infer<typeof AttemptStatusSchema>;

/** Who closed the attempt: the student, the server at the deadline, or an instructor or TA. */
export const SubmitReasonSchema = z.enum(["student", "deadline", "staff"]);
export type SubmitReason = z.infer<typeof SubmitReasonSchema>;

/** `pending`: some text or parameter answer waits for a grader. */
export const GradingStateSchema = z.enum(["not_submitted", "pending", "graded"]);
export type GradingState = z.infer<typeof GradingStateSchema>;

const instant = z.iso.datetime();

export const AttemptSummarySchema = z.object({
  id: z.uuid(),
  placementId: z.uuid(),
  /** 1 for a student's first attempt at this placement, 2 for the second, ... */
  number: z.number().int().min(1),
  status: AttemptStatusSchema,
  startedAt: instant,
  /** When the server closes the attempt: start + time limit + extra time, capped by the due date; null if never. */
  deadlineAt: instant.nullable(),
  submittedAt: instant.nullable(),
  submitReason: SubmitReasonSchema.nullable(),
  gradingState: GradingStateSchema,
  releasedAt: instant.nullable(),
  /** The total, once every question is graded; for students only after release. */
  score: z.number().nullable(),
  maxScore: z.number(),
});
export type AttemptSummary = z.output<typeof AttemptSummarySchema>;

export const CriterionResultSchema = z.object({
  id: CriterionIdSchema,
  label: z.string(),
  points: z.number(),
  maxPoints: z.number(),
  /** What was found, in a sentence for the student (the grader's), or a person's comment. */
  comment: z.string().default(""),
  /** A `manual` criterion the grader left for a person; `points` is 0 until one scores it. */
  pending: z.boolean().default(false),
});
export type CriterionResult = z.output<typeof CriterionResultSchema>;

/**
 * The three images the grader keeps of a parameter answer, rendered the same way (size, mode): URLs of PNGs that
 * name their content, so they can be cached for good.
 */
export const GradedImagesSchema = z.object({
  mode: z.enum(["dvr", "ir"]),
  width: z.number().int(),
  height: z.number().int(),
  student: z.string(),
  reference: z.string(),
  difference: z.string(),
  /** The foreground-weighted SSIM of the student's render against the reference, 1 for identical. */
  similarity: z.number().nullable(),
});
export type GradedImages = z.output<typeof GradedImagesSchema>;

export const QuestionResultSchema = z.object({
  questionId: QuestionIdSchema,
  points: z.number(),
  maxPoints: z.number(),
  feedback: z.string(),
  criteria: z.array(CriterionResultSchema),
  /** The grader's images of a parameter answer: the student's render, the reference and their difference. */
  images: GradedImagesSchema.nullable().default(null),
  /** Choice questions, when the quiz reveals answers after release. */
  correctOptionIds: z.array(OptionIdSchema).optional(),
  explanation: z.string().optional(),
  /**
   * The author's feedback (Markdown) on each option the student chose, in the options' order, under the same rule as
   * `correctOptionIds`; chosen options without feedback are left out.
   */
  optionFeedback: z.array(z.object({ optionId: OptionIdSchema, feedback: z.string() })).optional(),
});
export type QuestionResult = z.output<typeof QuestionResultSchema>;

export const AttemptResultsSchema = z.object({
  score: z.number(),
  maxScore: z.number(),
  questions: z.array(QuestionResultSchema),
});
export type AttemptResults = z.output<typeof AttemptResultsSchema>;

/** Everything the quiz player needs to show or resume an attempt, on any device. */
export const AttemptViewSchema = z.object({
  attempt: AttemptSummarySchema,
  /** The server's clock when it answered, so the player's timer can correct for a wrong client clock. */
  serverTime: instant,
  quiz: StudentQuizSchema,
  answers: z.array(AnswerRecordSchema),
  results: AttemptResultsSchema.nullable(),
});
export type AttemptView = z.output<typeof AttemptViewSchema>;
