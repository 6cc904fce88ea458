// The sentence under the criterion pass rates: for each parameter task, the criterion most students miss, in
// words ("62% miss the cutting box on Q18"), since that is what an instructor looks for in the bars.
import type { CriterionStatistics } from "@volumevisual/quiz-schema";

/** The criterion with the lowest pass rate (the first of a tie), or null when none has answers. */
export function mostMissed(criteria: readonly CriterionStatistics[]): CriterionStatistics | null {
  let worst: CriterionStatistics | null = null;
  for (const c of criteria)
    if (c.passRate !== null && c.n > 0 && (worst === null || c.passRate < worst.passRate!)) worst = c;
  return worst;
}

/** "62% miss “Cutting box encloses the eye” on Q18 (31 of 50 did not earn all of its points)." */
export function mostMissedWords(question: string, criteria: readonly CriterionStatistics[]): string {
  const worst = mostMissed(criteria);
  if (!worst) return `${question}: no scored answers yet.`;
  const missed = worst.n - worst.full;
  if (missed === 0) return `${question}: every answer earned every criterion.`;
  return `${Math.round((missed / worst.n) * 100)}% miss “${worst.label}” on ${question} (${missed} of ${worst.n} did not earn all of its points).`;
}
