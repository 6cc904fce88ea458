// Identical answers, graded at once. Parameter answers are the same for grading when the grader gave them the
// same points on every criterion (criterion id -> points, whatever the order or the sentences); text answers when
// they read the same once compatibility forms (NFKC), case, punctuation and whitespace are set aside. Grouping is
// exact (equal keys, no similarity threshold) and deterministic: groups come in the order of their first member in
// the queue, members in queue order, and a group's id is a hash of its key, so it stays while its members change.
import { createHash } from "node:crypto";
import type { AnswerGroup, CriterionResult } from "@volumevisual/quiz-schema";

/**
 * The key of a parameter answer's criterion results: null while one is pending (a person must still judge it) or
 * there are none, since such answers are not yet the same for grading.
 */
export function criteriaKey(criteria: readonly CriterionResult[]): string | null {
  if (criteria.length === 0 || criteria.some((c) => c.pending)) return null;
  const pairs = criteria.map((c) => [c.id, c.points] as const).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));
  return JSON.stringify(pairs);
}

/**
 * A text answer with case, punctuation and whitespace set aside, after NFKC ("Ｔｈｅ  Ray-Casting!" -> "the
 * raycasting"). Symbols stay: "a < b" and "a > b" are different answers.
 */
export function normalizeText(text: string): string {
  return text
    .normalize("NFKC")
    .toLowerCase()
    .replace(/\p{P}+/gu, "")
    .replace(/\s+/gu, " ")
    .trim();
}

/** The key of a text answer; null for an empty one (nothing to grade alike). */
export function textKey(text: string): string | null {
  const n = normalizeText(text);
  return n === "" ? null : n;
}

export interface Groupable {
  attemptId: string;
  /** Equal keys group; null never groups. */
  key: string | null;
  /** What the group shares, in words (the first member's is kept). */
  summary: string;
}

export const groupId = (key: string) => createHash("sha256").update(key).digest("hex").slice(0, 16);

/** Groups of two or more answers with equal keys, in the order of `items` (the queue's). */
export function groupAnswers(items: readonly Groupable[]): AnswerGroup[] {
  const byKey = new Map<string, AnswerGroup>();
  for (const item of items) {
    if (item.key === null) continue;
    const group = byKey.get(item.key);
    if (group) group.attemptIds.push(item.attemptId);
    else byKey.set(item.key, { id: groupId(item.key), attemptIds: [item.attemptId], summary: item.summary });
  }
  return [...byKey.values()].filter((g) => g.attemptIds.length >= 2);
}
