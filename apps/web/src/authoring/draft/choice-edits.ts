// Edits of a choice question's options that keep its answer key in step: renaming an option renames it among the
// correct ones, removing one removes it there, and a multiple-choice key stays in the options' order (as the
// player sends answers), so an edit never turns a correct key into an issue by itself.
import type { QuestionInput } from "@volumevisual/quiz-schema";
import type { DraftQuestion } from "../question-props.ts";

export type ChoiceQuestion = DraftQuestion<"single-choice"> | DraftQuestion<"multiple-choice">;
export type OptionInput = ChoiceQuestion["options"][number];

export const correctIds = (q: ChoiceQuestion): string[] =>
  q.kind === "multiple-choice" ? [...q.correct] : q.correct ? [q.correct] : [];

function withKey(q: ChoiceQuestion, options: OptionInput[], correct: string[]): ChoiceQuestion {
  if (q.kind === "single-choice") return { ...q, options, correct: correct[0] ?? "" };
  const order = options.map((o) => o.id);
  const sorted = [...correct].sort((a, b) => order.indexOf(a) - order.indexOf(b));
  return { ...q, options, correct: sorted };
}

/** The first of a, b, ..., z (then o27, o28, ...) that no option has. */
export function freeOptionId(options: readonly { id: string }[]): string {
  const used = new Set(options.map((o) => o.id));
  for (let c = 97; c <= 122; c++) if (!used.has(String.fromCharCode(c))) return String.fromCharCode(c);
  for (let n = 27; ; n++) if (!used.has(`o${n}`)) return `o${n}`;
}

export function updateOption(q: ChoiceQuestion, i: number, patch: Partial<OptionInput>): ChoiceQuestion {
  const old = q.options[i];
  if (!old) return q;
  const options = q.options.map((o, j) => (j === i ? { ...o, ...patch } : o));
  const renamed = patch.id !== undefined && patch.id !== old.id ? patch.id : null;
  return withKey(
    q,
    options,
    correctIds(q).map((c) => (renamed !== null && c === old.id ? renamed : c)),
  );
}

export function moveOption(q: ChoiceQuestion, from: number, to: number): ChoiceQuestion {
  if (from < 0 || from >= q.options.length || to < 0 || to >= q.options.length || from === to) return q;
  const options = [...q.options];
  const [o] = options.splice(from, 1);
  options.splice(to, 0, o!);
  return withKey(q, options, correctIds(q));
}

export function removeOption(q: ChoiceQuestion, i: number): ChoiceQuestion {
  const id = q.options[i]?.id;
  if (id === undefined) return q;
  return withKey(
    q,
    q.options.filter((_, j) => j !== i),
    correctIds(q).filter((c) => c !== id),
  );
}

export function addOption(q: ChoiceQuestion): ChoiceQuestion {
  return withKey(q, [...q.options, { id: freeOptionId(q.options), text: "Another option" }], correctIds(q));
}

/** Marks an option correct or not: the one correct option of a single-choice question, or one of several. */
export function setCorrect(q: ChoiceQuestion, id: string, on: boolean): ChoiceQuestion {
  if (q.kind === "single-choice") return on ? { ...q, correct: id } : q;
  const rest = correctIds(q).filter((c) => c !== id);
  return withKey(q, q.options, on ? [...rest, id] : rest);
}

/** The question with its own shuffle setting, or none (the quiz's setting decides). */
export function setShuffle(q: ChoiceQuestion, shuffle: "inherit" | "on" | "off"): QuestionInput {
  const { shuffleOptions: _, ...rest } = q;
  return shuffle === "inherit" ? rest : { ...q, shuffleOptions: shuffle === "on" };
}
