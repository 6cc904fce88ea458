// What a new question of each kind starts with: content that passes QuizSchema as it stands, so that adding a
// question never adds an issue, and the author edits from something that works. A parameter task starts on the
// engine block (a small CT scan every installation ships) with defaultRenderParams and a one-criterion rubric that
// compares with the reference image; its reference starts as the starting state, which the rubric test then flags
// as unfair until the author sets a reference of their own (parameter-task/ParameterTaskEditor.tsx).
import { defaultRenderParams, type QuestionInput, type QuestionKind } from "@volumevisual/quiz-schema";

export const QUESTION_KINDS: readonly { kind: QuestionKind; label: string }[] = [
  { kind: "single-choice", label: "Single choice" },
  { kind: "multiple-choice", label: "Multiple choice" },
  { kind: "text", label: "Text answer" },
  { kind: "parameter-task", label: "Parameter task" },
];

export const kindLabel = (kind: string): string => QUESTION_KINDS.find((k) => k.kind === kind)?.label ?? kind;

/** The first of `q1`, `q2`, ... (or `<stem>1`, ...) that `taken` does not hold. */
export function freeId(taken: Iterable<string>, stem = "q"): string {
  const used = new Set(taken);
  for (let n = 1; ; n++) if (!used.has(`${stem}${n}`)) return `${stem}${n}`;
}

/** A copy's id: `<id>-copy`, then `<id>-copy2`, ... within 64 characters. */
export function copyId(id: string, taken: Iterable<string>): string {
  const used = new Set(taken);
  const stem = `${id.slice(0, 54)}-copy`;
  if (!used.has(stem)) return stem;
  for (let n = 2; ; n++) if (!used.has(`${stem}${n}`)) return `${stem}${n}`;
}

const ENGINE = { id: "engine" } as const;
/** The engine block's values are 8-bit (datasets/catalogue/engine.json). */
const ENGINE_RANGE = [0, 255] as const;

export function newQuestion(kind: QuestionKind, id: string): QuestionInput {
  switch (kind) {
    case "single-choice":
      return {
        kind,
        id,
        prompt: "Write the question here.",
        points: 1,
        options: [
          { id: "a", text: "The correct answer" },
          { id: "b", text: "A wrong answer" },
        ],
        correct: "a",
      };
    case "multiple-choice":
      return {
        kind,
        id,
        prompt: "Write the question here. Students choose every option that applies.",
        points: 2,
        options: [
          { id: "a", text: "A correct option" },
          { id: "b", text: "Another correct option" },
          { id: "c", text: "A wrong option" },
        ],
        correct: ["a", "b"],
        partialCredit: "right-minus-wrong",
      };
    case "text":
      return { kind, id, prompt: "Write the question here.", points: 5, maxLength: 5000 };
    case "parameter-task": {
      const params = defaultRenderParams({ dataset: ENGINE, valueRange: ENGINE_RANGE });
      return {
        kind,
        id,
        prompt: "Describe what the student should show in the rendering.",
        points: 10,
        scene: { dataset: ENGINE, panel: "dvr", controls: { transferFunction: true }, initial: params },
        referenceImage: "dvr",
        reference: structuredClone(params),
        rubric: {
          criteria: [
            {
              id: "match",
              kind: "image-ssim",
              label: "Your rendering looks like the reference image",
              points: 10,
              mode: "dvr",
            },
          ],
        },
      };
    }
  }
}
