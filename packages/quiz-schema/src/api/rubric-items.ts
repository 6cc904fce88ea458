// Rubric items of a text question in one placement (prisma/schema.prisma RubricItem): points a person applies to an
// answer, with a description the student reads after release and a note only graders read; their versions, the
// preview and apply of a re-score when an item's points or description change, and the comment library. Staff only:
// no schema here is ever part of a student's reply (students see applied items as criteria of their results).
import { z } from "zod";
import { QuestionIdSchema } from "../quiz/ids.ts";
import { storableText } from "../text.ts";
import { QuestionScoreSchema, StudentRefSchema } from "./grading.ts";

const PersonSchema = z.object({ id: z.uuid(), displayName: z.string() });
/** Points of one item: a deduction is negative. Finite, to the thousandth like every score (quiz/grading.ts). */
const ItemPointsSchema = z
  .number()
  .min(-1000)
  .max(1000)
  .refine((n) => Math.abs(n * 1000 - Math.round(n * 1000)) < 1e-6, "give points to the thousandth at most");
const DescriptionSchema = storableText(z.string().trim().min(1, "describe the item").max(500));
const GraderNoteSchema = storableText(z.string().max(2000));

export const RubricItemVersionSchema = z.object({
  version: z.number().int(),
  points: z.number(),
  description: z.string(),
  graderNote: z.string(),
  changedBy: PersonSchema.nullable(),
  reason: z.string(),
  at: z.iso.datetime(),
});
export type RubricItemVersion = z.output<typeof RubricItemVersionSchema>;

export const RubricItemSchema = z.object({
  id: z.uuid(),
  questionId: QuestionIdSchema,
  position: z.number().int(),
  points: z.number(),
  description: z.string(),
  /** Only graders read it; never in a student's reply. */
  graderNote: z.string(),
  /** The current version's number; an edit must name it (a stale one is refused with 409). */
  version: z.number().int(),
  /** Set once removed: still listed where an answer has it, never offered for new answers. */
  deletedAt: z.iso.datetime().nullable(),
  /** Every version, oldest first. */
  versions: z.array(RubricItemVersionSchema),
});
export type RubricItem = z.output<typeof RubricItemSchema>;

/** One answer as the rubric panel sees it: which items it has, the free adjustment and the feedback. */
export const RubricAnswerSchema = z.object({
  attemptId: z.uuid(),
  itemIds: z.array(z.uuid()),
  adjustment: z.number(),
  feedback: z.string(),
  points: z.number().nullable(),
  maxPoints: z.number(),
  /** The answer's score as the grading page shows it (null before anyone or anything scored it). */
  score: QuestionScoreSchema.nullable(),
});
export type RubricAnswer = z.output<typeof RubricAnswerSchema>;

export const RubricStateSchema = z.object({
  questionId: QuestionIdSchema,
  maxPoints: z.number(),
  /** Items offered (not removed) in their order, then removed ones that one of the answers still has. */
  items: z.array(RubricItemSchema),
  /** The answers asked for (`attemptIds`), in that order. */
  answers: z.array(RubricAnswerSchema),
  /** Whether the caller may edit, reorder, remove items and re-score (instructors). */
  canEdit: z.boolean(),
});
export type RubricState = z.output<typeof RubricStateSchema>;

/** Comma-separated attempt ids in a query string. */
export const AttemptIdListQuerySchema = z.object({
  attemptIds: z
    .string()
    .max(200 * 37)
    .default("")
    .transform((s) => (s === "" ? [] : s.split(",")))
    .pipe(z.array(z.uuid()).max(200)),
});

export const NewRubricItemSchema = z.object({
  points: ItemPointsSchema,
  description: DescriptionSchema,
  graderNote: GraderNoteSchema.default(""),
});
export type NewRubricItem = z.output<typeof NewRubricItemSchema>;

/** What an edit changes; what it leaves out stays. */
export const RubricItemChangeSchema = z.object({
  points: ItemPointsSchema.optional(),
  description: DescriptionSchema.optional(),
  graderNote: GraderNoteSchema.optional(),
});
export type RubricItemChange = z.output<typeof RubricItemChangeSchema>;

/** The preview's query: the proposed points and description (strings, as a query carries them). */
export const RubricItemPreviewQuerySchema = z.object({
  points: z.coerce.number().pipe(ItemPointsSchema).optional(),
  description: DescriptionSchema.optional(),
});

export const RubricItemEditSchema = RubricItemChangeSchema.extend({
  /** The version the preview was made for; the edit is refused (409) when the item changed since. */
  expectedVersion: z.number().int().min(1),
  reason: storableText(z.string().max(500)).default(""),
});
export type RubricItemEdit = z.output<typeof RubricItemEditSchema>;

/** One answer a re-score changes (or, points equal, only rewords): its points before and after. */
export const RescoreRowSchema = z.object({
  attemptId: z.uuid(),
  attemptNumber: z.number().int(),
  student: StudentRefSchema,
  oldPoints: z.number().nullable(),
  newPoints: z.number(),
  /** The student has seen this score (released): the history records what they saw. */
  released: z.boolean(),
});
export type RescoreRow = z.output<typeof RescoreRowSchema>;

export const RescorePreviewSchema = z.object({
  itemId: z.uuid(),
  /** Send it back with the edit. */
  expectedVersion: z.number().int(),
  /** Every answer that has the item, in the order of the students' names. */
  answers: z.array(RescoreRowSchema),
  /** How many of them change points. */
  changes: z.number().int(),
});
export type RescorePreview = z.output<typeof RescorePreviewSchema>;

export const RubricItemEditResultSchema = z.object({
  item: RubricItemSchema,
  rescored: z.array(RescoreRowSchema),
});
export type RubricItemEditResult = z.output<typeof RubricItemEditResultSchema>;

export const RubricOrderSchema = z.object({
  /** Every offered item of the question, in the new order. */
  itemIds: z.array(z.uuid()).min(1).max(200),
});

/** Score answers of one question with exactly these items (a group of answers at once): the same for each. */
export const RubricScoreInputSchema = z.object({
  attemptIds: z.array(z.uuid()).min(1).max(200),
  itemIds: z.array(z.uuid()).max(50),
  adjustment: z.number().min(-1000).max(1000).default(0),
  feedback: storableText(z.string().max(10_000)).default(""),
});
export type RubricScoreInput = z.output<typeof RubricScoreInputSchema>;

export const RubricScoreResultSchema = z.object({ scores: z.array(QuestionScoreSchema) });
export type RubricScoreResult = z.output<typeof RubricScoreResultSchema>;

export const GradingCommentSchema = z.object({
  id: z.uuid(),
  questionId: QuestionIdSchema,
  text: z.string(),
  uses: z.number().int(),
  createdAt: z.iso.datetime(),
});
export type GradingComment = z.output<typeof GradingCommentSchema>;

export const GradingCommentListSchema = z.object({ comments: z.array(GradingCommentSchema) });
export type GradingCommentList = z.output<typeof GradingCommentListSchema>;

export const NewGradingCommentSchema = z.object({
  text: storableText(z.string().trim().min(1, "write the comment").max(10_000)),
});

/**
 * An answer's points from its items: the items' points plus the free adjustment, kept within 0 and the question's
 * points, to the thousandth (as every score, apps/api/src/quiz/grading.ts `round`).
 */
export function rubricPoints(itemPoints: readonly number[], adjustment: number, maxPoints: number): number {
  const sum = itemPoints.reduce((n, p) => n + p, 0) + adjustment;
  return Math.round(Math.min(Math.max(sum, 0), maxPoints) * 1000) / 1000;
}
