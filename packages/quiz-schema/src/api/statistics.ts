// The statistics of one placement (GET /api/placements/{placementId}/statistics): item and test statistics by
// Moodle's quiz report formulas, per option and per rubric criterion, the students' parameters against the
// reference, the paper's Tables 2-5, and the survey report, each split by a grouping. Every score counts, whoever
// gave it (choice scoring, the grader, a person). The formulas are written out in docs/statistics.md.
import { z } from "zod";
import { HexColorSchema } from "../color.ts";
import { CriterionIdSchema, OptionIdSchema, QuestionIdSchema } from "../quiz/ids.ts";
import { BoxSchema } from "../quiz/rubric.ts";
import { SurveyCategoryIdSchema, SurveyIdSchema, SurveyItemIdSchema } from "../survey/survey.ts";

/**
 * Which attempt of each student counts: `first`, `last` (the default, as the LMS gradebook), `best` (highest total),
 * or `all` (every submitted attempt is a row, as Moodle's "all attempts").
 */
export const AttemptChoiceSchema = z.enum(["first", "last", "best", "all"]);
export type AttemptChoice = z.infer<typeof AttemptChoiceSchema>;

/** The tables `?format=csv&table=` downloads; `questions` is the default. */
export const StatisticsTableSchema = z.enum(["questions", "types", "options", "criteria", "survey", "survey-items"]);
export type StatisticsTable = z.infer<typeof StatisticsTableSchema>;

/**
 * A grouping's id: `survey:<itemId>` (a choice item of the placement's named survey, e.g. "survey:background"),
 * `lms:<setId>` (an LMS group set; `lms:all` for all groups), or `tags` (staff tags: each tag a group).
 */
export const GroupingIdSchema = z
  .string()
  .max(200)
  .regex(/^(survey:[a-z0-9][a-z0-9_-]*|lms:.+|tags)$/, 'a grouping id is "survey:<item id>", "lms:<set id>" or "tags"');

export const StatisticsQuerySchema = z.object({
  attempts: AttemptChoiceSchema.default("last"),
  group: GroupingIdSchema.optional(),
  format: z.enum(["json", "csv"]).default("json"),
  table: StatisticsTableSchema.default("questions"),
});
export type StatisticsQuery = z.output<typeof StatisticsQuerySchema>;

export const GroupingOptionSchema = z.object({
  id: GroupingIdSchema,
  kind: z.enum(["survey", "lms", "tags"]),
  label: z.string(),
  /** The groups it would make, with their sizes (students), for the picker. */
  groups: z.array(z.object({ key: z.string(), label: z.string(), size: z.number().int() })),
});
export type GroupingOption = z.output<typeof GroupingOptionSchema>;

/** Population SD divides by n (the paper's tables, PrairieLearn); sample SD by n - 1 (Moodle). */
const sd = { sdPopulation: z.number().nullable(), sdSample: z.number().nullable() };

/** Equal-width bins of percent of the maximum, [from, to) and the last closed. */
export const HistogramSchema = z.array(z.object({ from: z.number(), to: z.number(), count: z.number().int() }));

export const TestStatisticsSchema = z.object({
  /** Rows counted: students, or attempts when `attempts` is `all`. */
  n: z.number().int(),
  students: z.number().int(),
  maxScore: z.number(),
  /** In points of the test total; the percent forms divide by maxScore. */
  mean: z.number().nullable(),
  meanPercent: z.number().nullable(),
  median: z.number().nullable(),
  min: z.number().nullable(),
  max: z.number().nullable(),
  ...sd,
  /** Cronbach's alpha as Moodle's "coefficient of internal consistency", in percent; null under 2 items or rows. */
  cronbachAlpha: z.number().nullable(),
  errorRatio: z.number().nullable(),
  /** In points of the test total. */
  standardError: z.number().nullable(),
  histogram: HistogramSchema,
  /** PrairieLearn's "score per fifth": the mean percent of each fifth of the rows by total, lowest first. */
  fifths: z.array(z.number().nullable()),
  /** Answers not yet final (waiting for the grader or a person): left out, their rows too from the test figures. */
  pendingAnswers: z.number().int(),
});
export type TestStatistics = z.output<typeof TestStatisticsSchema>;

export const OptionStatisticsSchema = z.object({
  optionId: OptionIdSchema,
  text: z.string(),
  correct: z.boolean(),
  /** Rows that chose it, and that fraction of rows that answered the question. */
  count: z.number().int(),
  fraction: z.number().nullable(),
  /** Correlation of choosing it (0/1) with the rest of the test; null when nobody or everybody chose it. */
  pointBiserial: z.number().nullable(),
});
export type OptionStatistics = z.output<typeof OptionStatisticsSchema>;

export const CriterionStatisticsSchema = z.object({
  criterionId: CriterionIdSchema,
  label: z.string(),
  kind: z.string(),
  maxPoints: z.number(),
  /** Scored answers with a result for this criterion. */
  n: z.number().int(),
  /** Earned all of its points. */
  full: z.number().int(),
  /** Earned some but not all. */
  partial: z.number().int(),
  /** Mean points earned, in percent of maxPoints. */
  meanPercent: z.number().nullable(),
  /** full / n. */
  passRate: z.number().nullable(),
});
export type CriterionStatistics = z.output<typeof CriterionStatisticsSchema>;

/** The students' settings against the reference, one value per counted answer, in no particular order. */
export const ParameterDistributionSchema = z.discriminatedUnion("kind", [
  z.object({
    kind: z.literal("number"),
    /** The RenderParams field, e.g. "isovalue" or "lighting.diffuse", and its label. */
    parameter: z.string(),
    label: z.string(),
    reference: z.number().nullable(),
    /** A rubric criterion's accepted range for it, when one constrains it. */
    accepted: z.object({ min: z.number().nullable(), max: z.number().nullable() }).nullable(),
    values: z.array(z.number()),
  }),
  z.object({
    kind: z.literal("cutting-box"),
    criterionId: CriterionIdSchema.nullable(),
    label: z.string(),
    /** The kept box of the reference, and the criterion's feature box with its mode. */
    reference: BoxSchema.nullable(),
    target: z.object({ box: BoxSchema, mode: z.enum(["enclose", "exclude"]) }).nullable(),
    values: z.array(BoxSchema),
  }),
  z.object({
    kind: z.literal("tf-color"),
    criterionId: CriterionIdSchema,
    label: z.string(),
    /** The normalized data value the criterion reads the transfer function at. */
    value: z.number(),
    target: HexColorSchema,
    reference: HexColorSchema.nullable(),
    values: z.array(HexColorSchema),
  }),
]);
export type ParameterDistribution = z.output<typeof ParameterDistributionSchema>;

export const QuestionStatisticsSchema = z.object({
  questionId: QuestionIdSchema,
  title: z.string(),
  kind: z.enum(["single-choice", "multiple-choice", "text", "parameter-task"]),
  /** Data set related (a parameter task, or a question that shows a data set), as the paper's Table 5 splits. */
  datasetRelated: z.boolean(),
  maxPoints: z.number(),
  /** Scored answers counted (an unanswered question of a submitted attempt scores 0 and counts). */
  n: z.number().int(),
  mean: z.number().nullable(),
  meanPercent: z.number().nullable(),
  ...sd,
  median: z.number().nullable(),
  min: z.number().nullable(),
  max: z.number().nullable(),
  /** Moodle's facility index: mean percent of the maximum. */
  facility: z.number().nullable(),
  /** Moodle's discrimination index (item against the rest of the test), in percent. */
  discrimination: z.number().nullable(),
  discriminativeEfficiency: z.number().nullable(),
  /** Moodle's flags, e.g. "low-discriminative-efficiency" (below 15%), "negative-discrimination", "too-easy". */
  flags: z.array(z.enum(["low-discriminative-efficiency", "negative-discrimination", "too-easy", "too-hard"])),
  /** Who gave the counted scores. */
  sources: z.object({ auto: z.number().int(), grader: z.number().int(), staff: z.number().int() }),
  pending: z.number().int(),
  histogram: HistogramSchema,
  options: z.array(OptionStatisticsSchema).nullable(),
  criteria: z.array(CriterionStatisticsSchema).nullable(),
  parameters: z.array(ParameterDistributionSchema).nullable(),
});
export type QuestionStatistics = z.output<typeof QuestionStatisticsSchema>;

/** The paper's Table 5: per student, the mean percent over the questions of a type; then mean and SD over students. */
export const QuestionTypeSchema = z.enum(["all", "data-set", "non-data-set", "text", "choice", "parameter"]);
export const TypeStatisticsSchema = z.object({
  type: QuestionTypeSchema,
  label: z.string(),
  questions: z.number().int(),
  n: z.number().int(),
  meanPercent: z.number().nullable(),
  sdPopulation: z.number().nullable(),
});
export type TypeStatistics = z.output<typeof TypeStatisticsSchema>;

export const SurveyItemStatisticsSchema = z.object({
  itemId: SurveyItemIdSchema,
  label: z.string(),
  text: z.string(),
  category: SurveyCategoryIdSchema,
  kind: z.enum(["likert", "choice", "text"]),
  reverse: z.boolean(),
  /** Answers counted (1-5, after reverse coding), and "not applicable" answers left out. */
  n: z.number().int(),
  notApplicable: z.number().int(),
  mean: z.number().nullable(),
  sdPopulation: z.number().nullable(),
  median: z.number().nullable(),
  q1: z.number().nullable(),
  q3: z.number().nullable(),
  /** Likert: how many answered 1..5 as asked (before reverse coding), for the diverging bars; choice: per option. */
  counts: z.array(z.object({ key: z.string(), label: z.string(), count: z.number().int() })),
});

export const SurveyCategoryStatisticsSchema = z.object({
  category: SurveyCategoryIdSchema,
  label: z.string(),
  items: z.number().int(),
  /** Respondents with at least one rating in the category. */
  n: z.number().int(),
  /** Over respondents, each the mean of their ratings in the category (Table 2). */
  mean: z.number().nullable(),
  sdPopulation: z.number().nullable(),
  /** Cronbach's alpha (0-1) over the respondents who rated every item of the category. */
  cronbachAlpha: z.number().nullable(),
});

export const SurveyGroupReportSchema = z.object({
  key: z.string(),
  label: z.string(),
  respondents: z.number().int(),
  /** Fewer than 5 respondents: no figure is shown, only this flag (docs/survey.md "Small groups"). */
  suppressed: z.boolean(),
  /** "all categories" of Table 2 is the category "all". */
  categories: z.array(SurveyCategoryStatisticsSchema),
  items: z.array(SurveyItemStatisticsSchema),
  /** Open answers, in no order that links them to anyone. */
  openAnswers: z.array(z.object({ itemId: SurveyItemIdSchema, texts: z.array(z.string()) })),
});

export const SurveyReportSchema = z.object({
  surveyId: SurveyIdSchema,
  title: z.string(),
  anonymous: z.boolean(),
  respondents: z.number().int(),
  /** "all" first, then one per group of the grouping. */
  groups: z.array(SurveyGroupReportSchema),
});
export type SurveyReport = z.output<typeof SurveyReportSchema>;

export const GroupStatisticsSchema = z.object({
  /** "all" for everyone; else the group's key within the grouping. */
  key: z.string(),
  label: z.string(),
  test: TestStatisticsSchema,
  questions: z.array(QuestionStatisticsSchema),
  types: z.array(TypeStatisticsSchema),
});
export type GroupStatistics = z.output<typeof GroupStatisticsSchema>;

export const PlacementStatisticsSchema = z.object({
  placementId: z.uuid(),
  title: z.string(),
  quizTitle: z.string(),
  generatedAt: z.iso.datetime(),
  attempts: AttemptChoiceSchema,
  grouping: GroupingOptionSchema.nullable(),
  groupings: z.array(GroupingOptionSchema),
  /** "all" first, then one per group of the grouping (a student in several groups counts in each). */
  groups: z.array(GroupStatisticsSchema),
  survey: SurveyReportSchema.nullable(),
});
export type PlacementStatistics = z.output<typeof PlacementStatisticsSchema>;

/** Staff tags of the course's students, for the statistics page's tag editor. */
export const StudentTagsSchema = z.object({
  students: z.array(z.object({ userId: z.uuid(), name: z.string(), tags: z.array(z.string()) })),
});
export type StudentTags = z.output<typeof StudentTagsSchema>;
export const StudentTagInputSchema = z.object({
  tags: z
    .array(
      z
        .string()
        .trim()
        .min(1)
        .max(40)
        .regex(/^[^\p{Cc}\p{Cs}]+$/u, "a tag is plain text"),
    )
    .max(20),
});
export type StudentTagInput = z.output<typeof StudentTagInputSchema>;
