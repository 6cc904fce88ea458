// A survey: rating items on a five-point Likert scale, choice items (a student's background, for splitting the
// statistics) and open text, in categories. The paper's S1-S21 (Appendix A.1) ship as surveys/volumevisual-paper.yaml;
// docs/survey.md describes the file format, anonymity and the reports.
import { z } from "zod";
import { storableText } from "../text.ts";

const slug = (what: string) =>
  z
    .string()
    .min(1)
    .max(64)
    .regex(/^[a-z0-9][a-z0-9_-]*$/, `${what} must be lowercase letters, digits, "-" or "_" (like "s1")`);

export const SurveyIdSchema = slug("a survey id");
export const SurveyItemIdSchema = slug("a survey item id");
export const SurveyCategoryIdSchema = slug("a survey category id");

/** The five points of the scale, 1 "Strongly disagree" to 5 "Strongly agree" (the paper's section 5.2). */
export const LIKERT_LABELS = ["Strongly disagree", "Disagree", "Neutral", "Agree", "Strongly agree"] as const;

const itemBase = {
  id: SurveyItemIdSchema,
  /** Shown before the text, e.g. "S1". */
  label: z.string().min(1).max(20),
  text: z.string().min(1).max(1000),
  category: SurveyCategoryIdSchema,
};

export const LikertItemSchema = z.object({
  ...itemBase,
  kind: z.literal("likert"),
  /** Agreement means a worse rating: statistics use 6 - answer, so that higher is always better. */
  reverse: z.boolean().default(false),
  /** Offer "Not applicable"; such answers are left out of every statistic. */
  allowNotApplicable: z.boolean().default(true),
});

export const SurveyChoiceItemSchema = z.object({
  ...itemBase,
  kind: z.literal("choice"),
  options: z
    .array(z.object({ id: SurveyItemIdSchema, text: z.string().min(1).max(200) }))
    .min(2)
    .max(12),
});

export const SurveyTextItemSchema = z.object({
  ...itemBase,
  kind: z.literal("text"),
  maxLength: z.number().int().min(1).max(5000).default(2000),
});

export const SurveyItemSchema = z.discriminatedUnion("kind", [
  LikertItemSchema,
  SurveyChoiceItemSchema,
  SurveyTextItemSchema,
]);

export const SurveyCategorySchema = z.object({
  id: SurveyCategoryIdSchema,
  label: z.string().min(1).max(80),
  /** Left out of the rating tables (Table 2): e.g. background questions used only for grouping. */
  rated: z.boolean().default(true),
});

export const SurveySchema = z
  .object({
    schemaVersion: z.literal(1),
    id: SurveyIdSchema,
    title: z.string().min(1).max(200),
    description: z.string().max(5000).default(""),
    categories: z.array(SurveyCategorySchema).min(1).max(20),
    items: z.array(SurveyItemSchema).min(1).max(100),
  })
  .superRefine((s, ctx) => {
    const categories = new Set(s.categories.map((c) => c.id));
    const ids = new Set<string>();
    s.items.forEach((item, i) => {
      if (ids.has(item.id)) ctx.addIssue({ code: "custom", path: ["items", i, "id"], message: "duplicate item id" });
      ids.add(item.id);
      if (!categories.has(item.category))
        ctx.addIssue({ code: "custom", path: ["items", i, "category"], message: `no category "${item.category}"` });
    });
  });

export type Survey = z.output<typeof SurveySchema>;
export type SurveyInput = z.input<typeof SurveySchema>;
export type SurveyItem = z.output<typeof SurveyItemSchema>;
export type LikertItem = z.output<typeof LikertItemSchema>;
export type SurveyCategory = z.output<typeof SurveyCategorySchema>;

/**
 * One answer per item: a Likert point 1-5, "na" (not applicable), a choice option's id, or text. A missing key is
 * an item left blank. The server checks each value against the item's kind (apps/api/src/survey/).
 */
export const SurveyAnswerValueSchema = z.union([
  z.number().int().min(1).max(5),
  z.literal("na"),
  storableText(z.string().max(5000)),
]);
export const SurveyAnswersSchema = z.record(SurveyItemIdSchema, SurveyAnswerValueSchema);
export type SurveyAnswerValue = z.output<typeof SurveyAnswerValueSchema>;
export type SurveyAnswers = z.output<typeof SurveyAnswersSchema>;
