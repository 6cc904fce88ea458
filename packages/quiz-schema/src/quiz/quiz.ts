// A quiz as authors write it (YAML or JSON) and as the server stores it: settings and questions, with answer keys,
// rubrics and reference parameters. Persisted quizzes carry `schemaVersion`; read them with `migrateQuiz`
// (migrate.ts), which upgrades older versions, never with the schema directly.
import { z } from "zod";
import { QuizIdSchema } from "./ids.ts";
import { QuestionSchema, type Question } from "./question.ts";
import type { RubricCriterion } from "./rubric.ts";
import { sameDataset } from "./scene.ts";

export const QUIZ_SCHEMA_VERSION = 1;

/** Defaults for every placement of the quiz; an instructor may override each per placement (PlacementSettings). */
export const QuizSettingsSchema = z.object({
  /** How many attempts a student may start; null means no limit. */
  attemptsAllowed: z.number().int().min(1).max(100).nullable().default(1),
  /** Minutes from the start of an attempt until the server submits it; null means no limit. */
  timeLimitMinutes: z.number().int().min(1).max(10_080).nullable().default(null),
  /** After this instant no attempt may start and running ones are submitted; null means none. */
  dueAt: z.iso.datetime({ offset: true }).nullable().default(null),
  /** Each attempt gets its own question order (kept when it resumes). */
  shuffleQuestions: z.boolean().default(false),
  /** Each attempt gets its own option order in choice questions, unless a question says otherwise. */
  shuffleOptions: z.boolean().default(false),
  /** After release, students also see the correct options and each question's explanation. */
  revealAnswersAfterRelease: z.boolean().default(true),
});
export type QuizSettings = z.output<typeof QuizSettingsSchema>;

export const QuizSchema = z
  .object({
    schemaVersion: z.literal(QUIZ_SCHEMA_VERSION),
    id: QuizIdSchema,
    title: z.string().min(1).max(200),
    /** Shown before a student starts (Markdown). */
    description: z.string().max(10_000).default(""),
    settings: QuizSettingsSchema.prefault({}),
    questions: z.array(QuestionSchema).min(1).max(200),
  })
  .superRefine((quiz, ctx) => {
    const ids = new Set<string>();
    quiz.questions.forEach((q, i) => {
      const at = (...path: (string | number)[]) => ["questions", i, ...path];
      if (ids.has(q.id)) ctx.addIssue({ code: "custom", path: at("id"), message: `duplicate question id "${q.id}"` });
      ids.add(q.id);
      for (const issue of questionIssues(q))
        ctx.addIssue({ code: "custom", path: at(...issue.path), message: issue.message });
    });
  });

export type Quiz = z.output<typeof QuizSchema>;
export type QuizInput = z.input<typeof QuizSchema>;

interface Issue {
  path: (string | number)[];
  message: string;
}

/** Cross-field rules that a single field's schema cannot state. */
function questionIssues(q: Question): Issue[] {
  const issues: Issue[] = [];
  if (q.scene && !sameDataset(q.scene.initial.dataset, q.scene.dataset))
    issues.push({ path: ["scene", "initial", "dataset"], message: "must be the scene's dataset" });
  const figureIds = new Set<string>();
  q.figures.forEach((f, i) => {
    if (figureIds.has(f.id)) issues.push({ path: ["figures", i, "id"], message: `duplicate figure id "${f.id}"` });
    figureIds.add(f.id);
  });
  switch (q.kind) {
    case "single-choice":
    case "multiple-choice": {
      const optionIds = new Set<string>();
      q.options.forEach((o, i) => {
        if (optionIds.has(o.id)) issues.push({ path: ["options", i, "id"], message: `duplicate option id "${o.id}"` });
        optionIds.add(o.id);
      });
      const correct = q.kind === "single-choice" ? [q.correct] : q.correct;
      correct.forEach((id, i) => {
        if (!optionIds.has(id)) {
          const path = q.kind === "single-choice" ? ["correct"] : ["correct", i];
          issues.push({ path, message: `"${id}" is not one of the options (${[...optionIds].join(", ")})` });
        }
      });
      if (new Set(correct).size !== correct.length)
        issues.push({ path: ["correct"], message: "lists an option twice" });
      break;
    }
    case "parameter-task": {
      if (!sameDataset(q.reference.dataset, q.scene.dataset))
        issues.push({ path: ["reference", "dataset"], message: "must be the scene's dataset" });
      const total = q.rubric.criteria.reduce((sum, c) => sum + c.points, 0);
      if (Math.abs(total - q.points) > 1e-9)
        issues.push({
          path: ["rubric", "criteria"],
          message: `criteria add up to ${total} points but the question is worth ${q.points}`,
        });
      const variantIds = new Set<string>();
      q.variants?.forEach((v, i) => {
        if (variantIds.has(v.id))
          issues.push({ path: ["variants", i, "id"], message: `duplicate variant id "${v.id}"` });
        variantIds.add(v.id);
        if (!sameDataset(v.reference.dataset, q.scene.dataset))
          issues.push({ path: ["variants", i, "reference", "dataset"], message: "must be the scene's dataset" });
        const sum = v.rubric?.criteria.reduce((n, c) => n + c.points, 0);
        if (sum !== undefined && Math.abs(sum - q.points) > 1e-9)
          issues.push({
            path: ["variants", i, "rubric", "criteria"],
            message: `criteria add up to ${sum} points but the question is worth ${q.points}`,
          });
      });
      // A student graded on how their image compares with a reference must be able to see that reference; and
      // students read the labels before submitting, so a label must not give away a threshold.
      q.rubric.criteria.forEach((c, i) => {
        const revealed = revealedThreshold(c);
        if (revealed !== null)
          issues.push({
            path: ["rubric", "criteria", i, "label"],
            message: `the label gives away the threshold ${revealed}; students see labels before they submit, so say what is checked, not the numbers`,
          });
        if (c.kind === "image-ssim" && q.referenceImage === "none")
          issues.push({
            path: ["rubric", "criteria", i],
            message: `criterion "${c.id}" compares with the reference image, so referenceImage must be dvr or ir, not none`,
          });
      });
      break;
    }
    case "text":
      break;
  }
  return issues;
}

/** The first number of a criterion's settings that its label spells out, or null. */
function revealedThreshold(c: RubricCriterion): number | null {
  const settings: (number | undefined)[] = [];
  switch (c.kind) {
    case "parameter-range":
    case "view-range":
      settings.push(c.min, c.max);
      break;
    case "tf-opacity":
      settings.push(c.from, c.to, c.min, c.max);
      break;
    case "tf-color":
      settings.push(c.value, c.fullCreditDeltaE, c.zeroCreditDeltaE);
      break;
    case "image-ssim":
      settings.push(c.fullCreditAt, c.zeroCreditAt);
      break;
    case "view-direction":
      settings.push(c.maxAngleDeg);
      break;
    case "lighting-on":
      settings.push(c.minDiffuse);
      break;
    case "cutting-box":
      // The box's edges of 0 and 1 (the whole axis) reveal nothing.
      settings.push(
        ...Object.values(c.box)
          .flat()
          .filter((v) => v !== 0 && v !== 1),
        c.maxKeptFraction,
      );
      break;
    case "manual":
      break;
  }
  const numbers = (c.label.match(/\d+(?:\.\d+)?|\.\d+/g) ?? []).map(Number);
  const hit = settings.find((v) => v !== undefined && numbers.some((n) => Math.abs(n - v) < 1e-9));
  return hit ?? null;
}
