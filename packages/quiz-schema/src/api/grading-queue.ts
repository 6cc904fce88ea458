// Grading one question across students (the TA dashboard's question page, apps/api/src/routes/dashboard-questions.ts):
// the queue of answers in the placement's stable random order with how many are reviewed, groups of identical
// answers, one answer with what each criterion checked in it, accepting the grader's score, and scoring a group.
// In anonymous grading a TA's replies carry aliases only; `name` is then null.
import { z } from "zod";
import { AnswerValueSchema } from "../quiz/answer.ts";
import { QuestionIdSchema } from "../quiz/ids.ts";
import { QuestionSchema } from "../quiz/question.ts";
import { QuestionScoreSchema, ScoreInputSchema, ScoreSourceSchema, ScoreStatusSchema } from "./grading.ts";

/** A student as the grading page shows them: `label` is the alias in anonymous grading for TAs, else the name. */
export const GradingStudentSchema = z.object({
  label: z.string(),
  /** "Student 7K3QX": the same for this placement on every page, and never the same across placements. */
  alias: z.string(),
  /** null for a TA when the placement grades anonymously. */
  name: z.string().nullable(),
});
export type GradingStudent = z.output<typeof GradingStudentSchema>;

export const QueueItemSchema = z.object({
  attemptId: z.uuid(),
  attemptNumber: z.number().int(),
  student: GradingStudentSchema,
  /** null: no score yet (the attempt was submitted before this question existed in it). */
  status: ScoreStatusSchema.nullable(),
  points: z.number().nullable(),
  maxPoints: z.number(),
  source: ScoreSourceSchema.nullable(),
  /** A person has looked at this score: scored it, or accepted the grader's. */
  reviewed: z.boolean(),
  /** The group of identical answers this one belongs to (groups of two or more only). */
  groupId: z.string().nullable(),
});
export type QueueItem = z.output<typeof QueueItemSchema>;

/**
 * Answers that are the same for grading: parameter answers with the same points per criterion, or text answers
 * that are equal once case, whitespace and punctuation are set aside (NFKC).
 */
export const AnswerGroupSchema = z.object({
  id: z.string(),
  /** The members in queue order. */
  attemptIds: z.array(z.uuid()).min(2),
  /** What the members share, in words: the points per criterion, or the first member's text. */
  summary: z.string(),
});
export type AnswerGroup = z.output<typeof AnswerGroupSchema>;

export const QuestionQueueSchema = z.object({
  question: z.object({
    id: QuestionIdSchema,
    title: z.string(),
    kind: z.enum(["single-choice", "multiple-choice", "text", "parameter-task"]),
    points: z.number(),
  }),
  anonymous: z.boolean(),
  /** Which attempt of a student is graded here: each student's latest submitted attempt. */
  attempts: z.literal("latest-submitted"),
  progress: z.object({ reviewed: z.number().int(), total: z.number().int() }),
  /** Every student's latest submitted attempt, in the placement's stable random order. */
  items: z.array(QueueItemSchema),
  groups: z.array(AnswerGroupSchema),
});
export type QuestionQueue = z.output<typeof QuestionQueueSchema>;

/** One value of the answer that a criterion checks, beside what full points need ("ambient 0.05-0.35: 0.21"). */
export const CheckedValueSchema = z.object({
  name: z.string(),
  expected: z.string(),
  submitted: z.string(),
});
export type CheckedValue = z.output<typeof CheckedValueSchema>;

export const GradingAnswerSchema = z.object({
  attemptId: z.uuid(),
  attemptNumber: z.number().int(),
  student: GradingStudentSchema,
  submittedAt: z.iso.datetime().nullable(),
  /** The question in its staff form (rubric, reference, notes for graders), with the attempt's variant applied. */
  question: QuestionSchema,
  /** The variant of a parameter task this attempt got (quiz/variant.ts chosenVariantId); null when it has none. */
  variantId: z.string().nullable().default(null),
  answer: z.object({ version: z.number().int(), savedAt: z.iso.datetime(), value: AnswerValueSchema }).nullable(),
  score: QuestionScoreSchema.nullable(),
  /** Free points a person added or took on top of the criteria; 0 when none. */
  adjustment: z.number(),
  reviewed: z.boolean(),
  /** The mode the question asks the student to work in, which the live view starts in. */
  mode: z.enum(["dvr", "ir"]),
  /** Per rubric criterion of a parameter task, in rubric order: the answer's values it checks. */
  checks: z.array(z.object({ id: z.string(), values: z.array(CheckedValueSchema) })),
});
export type GradingAnswer = z.output<typeof GradingAnswerSchema>;

/** A person's score for several answers at once (a group); every attempt must be of the placement. */
export const GroupScoreInputSchema = z.object({
  attemptIds: z.array(z.uuid()).min(1).max(1000),
  score: ScoreInputSchema,
});
export type GroupScoreInput = z.output<typeof GroupScoreInputSchema>;

export const GroupScoreResultSchema = z.object({
  scores: z.array(QuestionScoreSchema.extend({ attemptId: z.uuid() })),
});
export type GroupScoreResult = z.output<typeof GroupScoreResultSchema>;
