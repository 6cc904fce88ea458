// The page's keyboard shortcuts as a pure function of a key press: digits toggle a parameter task's criteria (1-9,
// then 0 for the tenth), n next, p previous, a accept the grader's score. Never while typing in a field, nor with a
// modifier held (the browser's and the screen reader's own shortcuts stay theirs). For text questions the digits
// are the rubric panel's (grading/rubric), so they are not taken here.
import { digitIndex, isShortcut, type KeyPress } from "../../lib/dom/shortcut-keys.ts";

export type GradingKeyAction =
  { kind: "toggle"; index: number } | { kind: "next" } | { kind: "previous" } | { kind: "accept" };

export function gradingKey(e: KeyPress, question: { kind: string; criteria: number }): GradingKeyAction | null {
  if (!isShortcut(e)) return null;
  if (e.key === "n") return { kind: "next" };
  if (e.key === "p") return { kind: "previous" };
  if (e.key === "a") return { kind: "accept" };
  if (question.kind === "parameter-task") {
    const index = digitIndex(e.key, question.criteria);
    return index === null ? null : { kind: "toggle", index };
  }
  return null;
}

/** The shortcuts as the page lists them. */
export function shortcutList(kind: string): { keys: string; what: string }[] {
  return [
    ...(kind === "parameter-task" ? [{ keys: "1-9, 0", what: "toggle criterion 1-9, 10: full points or none" }] : []),
    ...(kind === "text" ? [{ keys: "1-9, 0", what: "apply rubric item 1-10 (rubric panel)" }] : []),
    { keys: "a", what: "accept the grader's score and go to the next answer" },
    { keys: "n", what: "next answer (skip)" },
    { keys: "p", what: "previous answer" },
  ];
}
