// Answers as the quiz player saves them. A parameter task's answer is the full RenderParams snapshot, so a grader
// can re-render exactly what the student saw. Saves are versioned by the client (a counter per question that
// only grows); the server keeps the highest version and answers a stale one with 409.
import { z } from "zod";
import { RenderParamsSchema, type RenderParams } from "../render-params.ts";
import { storableText } from "../text.ts";
import { OptionIdSchema, QuestionIdSchema } from "./ids.ts";
import type { Question } from "./question.ts";
import { sameDataset, type ControlGroup } from "./scene.ts";

export const ANSWER_SCHEMA_VERSION = 1;

export const SingleChoiceAnswerSchema = z.object({
  kind: z.literal("single-choice"),
  /** null: the student cleared the choice. */
  optionId: OptionIdSchema.nullable(),
});
export const MultipleChoiceAnswerSchema = z.object({
  kind: z.literal("multiple-choice"),
  optionIds: z
    .array(OptionIdSchema)
    .max(26)
    .refine((ids) => new Set(ids).size === ids.length, "lists an option twice"),
});
export const TextAnswerSchema = z.object({ kind: z.literal("text"), text: storableText(z.string().max(20_000)) });
export const ParameterAnswerSchema = z.object({ kind: z.literal("parameter-task"), params: RenderParamsSchema });

export const AnswerValueSchema = z.discriminatedUnion("kind", [
  SingleChoiceAnswerSchema,
  MultipleChoiceAnswerSchema,
  TextAnswerSchema,
  ParameterAnswerSchema,
]);
export type AnswerValue = z.output<typeof AnswerValueSchema>;
export type AnswerValueInput = z.input<typeof AnswerValueSchema>;

/** A save's version: a per-question counter the client increments on every change (int4, so < 2^31). */
export const AnswerVersionSchema = z.number().int().min(1).max(2_147_483_647);

export const SaveAnswerRequestSchema = z.object({
  version: AnswerVersionSchema,
  value: AnswerValueSchema,
});
export type SaveAnswerRequest = z.output<typeof SaveAnswerRequestSchema>;

export const SavedAnswerSchema = z.object({
  questionId: QuestionIdSchema,
  version: AnswerVersionSchema,
  savedAt: z.iso.datetime(),
});
export type SavedAnswer = z.output<typeof SavedAnswerSchema>;

export const AnswerRecordSchema = SavedAnswerSchema.extend({ value: AnswerValueSchema });
export type AnswerRecord = z.output<typeof AnswerRecordSchema>;

/** Why an answer does not fit its question, or null when it does. The server checks every save with it. */
export function answerProblem(question: Question, value: AnswerValue): string | null {
  if (value.kind !== question.kind) return `question ${question.id} is ${question.kind}, not ${value.kind}`;
  switch (value.kind) {
    case "single-choice":
    case "multiple-choice": {
      const options = new Set(question.kind === value.kind ? question.options.map((o) => o.id) : []);
      const chosen =
        value.kind === "single-choice" ? (value.optionId === null ? [] : [value.optionId]) : value.optionIds;
      const unknown = chosen.find((id) => !options.has(id));
      return unknown === undefined ? null : `"${unknown}" is not an option of question ${question.id}`;
    }
    case "text":
      return question.kind === "text" && value.text.length > question.maxLength
        ? `the answer is longer than ${question.maxLength} characters`
        : null;
    case "parameter-task": {
      if (question.kind !== "parameter-task") return null;
      if (!sameDataset(value.params.dataset, question.scene.dataset))
        return `question ${question.id} is about data set ${describe(question.scene.dataset)}, not ${describe(value.params.dataset)}`;
      const changed = lockedGroupsChanged(question.scene.controls, question.scene.initial, value.params);
      return changed.length === 0
        ? null
        : `these controls are not enabled in question ${question.id}: ${changed.join(", ")}`;
    }
  }
}

const groupValue: Record<ControlGroup, (p: RenderParams) => unknown> = {
  transferFunction: (p) => p.transferFunction,
  cutting: (p) => p.cutting,
  lighting: (p) => p.lighting,
  viewing: (p) => p.view,
  samplingRate: (p) => p.samplingRate,
  isovalue: (p) => p.isovalue,
  axes: (p) => p.axes,
};

/** Control groups that are disabled but whose values differ from the initial state. */
export function lockedGroupsChanged(
  controls: Record<ControlGroup, boolean>,
  initial: RenderParams,
  params: RenderParams,
): ControlGroup[] {
  return (Object.keys(groupValue) as ControlGroup[]).filter(
    (g) => !controls[g] && !nearlyEqual(groupValue[g](initial), groupValue[g](params)),
  );
}

function describe(d: { id: string; variable?: string | undefined }): string {
  return d.variable ? `${d.id} (${d.variable})` : d.id;
}

/** Structural equality with a tolerance for numbers (quaternions are renormalized on parse). */
function nearlyEqual(a: unknown, b: unknown): boolean {
  if (typeof a === "number" && typeof b === "number") return Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => nearlyEqual(x, b[i]));
  if (a && b && typeof a === "object" && typeof b === "object") {
    const ka = Object.keys(a).filter((k) => (a as Record<string, unknown>)[k] !== undefined);
    const kb = Object.keys(b).filter((k) => (b as Record<string, unknown>)[k] !== undefined);
    return (
      ka.length === kb.length &&
      ka.every((k) => nearlyEqual((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]))
    );
  }
  return a === b;
}
