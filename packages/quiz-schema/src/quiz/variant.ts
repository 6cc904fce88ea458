// Per-student variants of parameter tasks: an attempt's seed chooses one variant per question, the same one every
// time it is asked (on resume, for the reference image, for the grader and for a regrade). The chosen variant's
// prompt, reference and rubric replace the question's; everything that shows or grades a question of an attempt
// reads it through `questionForAttempt`, never the question's own reference.
import { mulberry32 } from "./project.ts";
import type { ParameterTask, Question } from "./question.ts";

/** The index of the variant an attempt with `seed` gets for question `questionId`, of `count` variants. */
export function variantIndex(seed: number, questionId: string, count: number): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < questionId.length; i++) h = Math.imul(h ^ questionId.charCodeAt(i), 0x01000193);
  return Math.floor(mulberry32((seed ^ h) >>> 0)() * count);
}

/** The id of the variant an attempt gets, or null when the question has none. */
export function chosenVariantId(q: Question, seed: number): string | null {
  if (q.kind !== "parameter-task" || !q.variants || q.variants.length === 0) return null;
  return q.variants[variantIndex(seed, q.id, q.variants.length)]!.id;
}

/** The question as the attempt with `seed` sees and is graded on it: its variant applied, the variant list gone. */
export function questionForAttempt<Q extends Question>(q: Q, seed: number): Q {
  if (q.kind !== "parameter-task") return q;
  const task: ParameterTask = q;
  const { variants, ...rest } = task;
  if (!variants || variants.length === 0) return q;
  const v = variants[variantIndex(seed, q.id, variants.length)]!;
  const resolved: ParameterTask = {
    ...rest,
    prompt: v.prompt ?? task.prompt,
    reference: v.reference,
    rubric: v.rubric ?? task.rubric,
  };
  return resolved as Q;
}
