// Questions in two forms. The student form (`Student*Schema`) is what a browser may receive while an attempt is
// open: no answer keys, rubrics, reference parameters, figure parameters, grader or author notes. The authoring
// form extends it with those. `toStudentQuestion` (project.ts) is the only way from one to the other, so the rule
// "an answer key never reaches a student before release" is carried by types, not by care.
import { z } from "zod";
import { RenderParamsSchema } from "../render-params.ts";
import { OptionIdSchema, QuestionIdSchema } from "./ids.ts";
import { RubricSchema } from "./rubric.ts";
import { FigureSchema, RenderModeSchema, SceneSchema, StudentFigureSchema } from "./scene.ts";

export const OptionSchema = z.object({ id: OptionIdSchema, text: z.string().min(1).max(2000) });
export type Option = z.output<typeof OptionSchema>;

/** An option as authors write it: with feedback shown to a student who chose it, after release (Markdown). */
export const AuthoringOptionSchema = OptionSchema.extend({ feedback: z.string().max(2000).optional() });
export type AuthoringOption = z.output<typeof AuthoringOptionSchema>;

/**
 * How a multiple-choice answer earns points (C correct options of N, R correct and W incorrect ones chosen):
 * - `all-or-nothing`: full points only for exactly the correct set;
 * - `right-minus-wrong`: max(0, R/C - W/(N - C)) of the points (Canvas' "partial credit"); a W term is 0 when
 *   every option is correct;
 * - `per-option`: each option is a true/false judgement, (options judged right)/N of the points.
 */
export const PartialCreditSchema = z.enum(["all-or-nothing", "right-minus-wrong", "per-option"]);
export type PartialCredit = z.infer<typeof PartialCreditSchema>;

/**
 * Fields of the authoring form that the student form declares as absent, so that an authoring question is not
 * assignable to a student one (the type checker refuses the leak) and parsing one as the other fails loudly.
 */
const absent = z.never().optional();
const hiddenFromStudents = { explanation: absent, authorNote: absent };

const studentBase = {
  ...hiddenFromStudents,
  id: QuestionIdSchema,
  /** A short label shown in navigation, e.g. "Q6". */
  title: z.string().min(1).max(80).optional(),
  /** The question text (Markdown). */
  prompt: z.string().min(1).max(10_000),
  points: z.number().positive().max(1000),
  /** The panel beside the text, for data set questions. */
  scene: SceneSchema.optional(),
};

const options = z.array(OptionSchema).min(2).max(26);

export const StudentSingleChoiceSchema = z.object({
  ...studentBase,
  kind: z.literal("single-choice"),
  options,
  correct: absent,
  figures: z.array(StudentFigureSchema).max(8).default([]),
});
export const StudentMultipleChoiceSchema = z.object({
  ...studentBase,
  kind: z.literal("multiple-choice"),
  options,
  correct: absent,
  partialCredit: PartialCreditSchema,
  figures: z.array(StudentFigureSchema).max(8).default([]),
});
export const StudentTextQuestionSchema = z.object({
  ...studentBase,
  kind: z.literal("text"),
  maxLength: z.number().int().min(1).max(20_000),
  graderNotes: absent,
  figures: z.array(StudentFigureSchema).max(8).default([]),
});
/** One aspect of a parameter task that will be graded, as a student is told before submitting. */
export const GradedAspectSchema = z.object({
  label: z.string(),
  points: z.number(),
  /** Judged by a person rather than the automatic grader. */
  byPerson: z.boolean(),
});
export type GradedAspect = z.output<typeof GradedAspectSchema>;

export const StudentParameterTaskSchema = z.object({
  ...studentBase,
  kind: z.literal("parameter-task"),
  scene: SceneSchema,
  /** Whether an image rendered from the (hidden) reference parameters is shown, and how. */
  referenceImage: z.enum(["none", "dvr", "ir"]),
  /** What will be graded, told before submitting: each rubric criterion's label and points, no thresholds. */
  gradedAspects: z.array(GradedAspectSchema).max(30),
  reference: absent,
  rubric: absent,
  figures: z.array(StudentFigureSchema).max(8).default([]),
});

export const StudentQuestionSchema = z.discriminatedUnion("kind", [
  StudentSingleChoiceSchema,
  StudentMultipleChoiceSchema,
  StudentTextQuestionSchema,
  StudentParameterTaskSchema,
]);

const authoringOptions = z.array(AuthoringOptionSchema).min(2).max(26);

/**
 * A rubric item a text question starts with in the grading dashboard: each placement of the quiz gets a copy,
 * which its staff may then edit (apps/api/src/dashboard/rubric-items.ts).
 */
export const TextRubricItemSchema = z.object({
  points: z.number().min(-1000).max(1000),
  description: z.string().min(1).max(500),
  graderNote: z.string().max(2000).optional(),
});
export type TextRubricItem = z.output<typeof TextRubricItemSchema>;

/**
 * One per-student variant of a parameter task (for example another target isovalue or color). An attempt's seed
 * chooses it (variant.ts); its prompt, reference and rubric replace the question's where given, and the attempt is
 * graded against them.
 */
export const ParameterVariantSchema = z.object({
  id: z
    .string()
    .min(1)
    .max(64)
    .regex(/^[a-z0-9][a-z0-9_-]*$/, 'a variant id must be lowercase letters, digits, "-" or "_"'),
  /** For staff: what distinguishes it, e.g. "isovalue 0.42". */
  label: z.string().max(200).default(""),
  prompt: z.string().min(1).max(10_000).optional(),
  reference: RenderParamsSchema,
  rubric: RubricSchema.optional(),
});
export type ParameterVariant = z.output<typeof ParameterVariantSchema>;

const authoring = {
  figures: z.array(FigureSchema).max(8).default([]),
  /** Shown to the student with the score, after release. */
  explanation: z.string().max(10_000).optional(),
  /** For instructors and TAs only: where a question comes from, what was adapted and why. */
  authorNote: z.string().max(10_000).optional(),
};

export const SingleChoiceQuestionSchema = StudentSingleChoiceSchema.extend({
  ...authoring,
  options: authoringOptions,
  shuffleOptions: z.boolean().optional(),
  correct: OptionIdSchema,
});
export const MultipleChoiceQuestionSchema = StudentMultipleChoiceSchema.extend({
  ...authoring,
  options: authoringOptions,
  partialCredit: PartialCreditSchema.default("right-minus-wrong"),
  shuffleOptions: z.boolean().optional(),
  correct: z.array(OptionIdSchema).min(1).max(26),
});
export const TextQuestionSchema = StudentTextQuestionSchema.extend({
  ...authoring,
  maxLength: z.number().int().min(1).max(20_000).default(5000),
  /** What a grader looks for; never shown to students. */
  graderNotes: z.string().max(10_000).optional(),
  /** The grading dashboard's starting rubric items for this question. */
  rubricItems: z.array(TextRubricItemSchema).max(30).optional(),
});
export const ParameterTaskSchema = StudentParameterTaskSchema.extend({
  ...authoring,
  referenceImage: RenderModeSchema.or(z.literal("none")).default("dvr"),
  /** Derived from the rubric for students (project.ts); an author writes the rubric. */
  gradedAspects: absent,
  /** The parameters the reference image is rendered from and the rubric compares against. */
  reference: RenderParamsSchema,
  rubric: RubricSchema,
  /** Per-student variants; without them every student gets the question as written. */
  variants: z.array(ParameterVariantSchema).min(2).max(20).optional(),
});

export const QuestionSchema = z.discriminatedUnion("kind", [
  SingleChoiceQuestionSchema,
  MultipleChoiceQuestionSchema,
  TextQuestionSchema,
  ParameterTaskSchema,
]);

export type StudentSingleChoice = z.output<typeof StudentSingleChoiceSchema>;
export type StudentMultipleChoice = z.output<typeof StudentMultipleChoiceSchema>;
export type StudentTextQuestion = z.output<typeof StudentTextQuestionSchema>;
export type StudentParameterTask = z.output<typeof StudentParameterTaskSchema>;
export type StudentQuestion = z.output<typeof StudentQuestionSchema>;
export type SingleChoiceQuestion = z.output<typeof SingleChoiceQuestionSchema>;
export type MultipleChoiceQuestion = z.output<typeof MultipleChoiceQuestionSchema>;
export type TextQuestion = z.output<typeof TextQuestionSchema>;
export type ParameterTask = z.output<typeof ParameterTaskSchema>;
export type Question = z.output<typeof QuestionSchema>;
export type QuestionInput = z.input<typeof QuestionSchema>;
export type QuestionKind = Question["kind"];
