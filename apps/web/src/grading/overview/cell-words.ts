// How the overview names each cell state, short (in the cell, with its color) and in words (the legend, the
// cell's accessible name). The meanings are in docs/grading.md "The grading overview".
import type { OverviewCell, OverviewCellState } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";

export const CELL_WORDS: Record<OverviewCellState, { mark: string; words: string }> = {
  grader: { mark: "G", words: "graded by the grader, not reviewed" },
  needs_review: { mark: "!", words: "needs review" },
  staff: { mark: "S", words: "scored by staff" },
  reviewed: { mark: "R", words: "reviewed (the grader's score accepted)" },
  auto: { mark: "A", words: "scored at submit (choice question)" },
  queued: { mark: "…", words: "waiting for the grader" },
  failed: { mark: "×", words: "grading failed" },
  not_answered: { mark: "–", words: "not answered" },
};

export const CELL_ORDER: OverviewCellState[] = [
  "needs_review",
  "failed",
  "queued",
  "grader",
  "reviewed",
  "staff",
  "auto",
  "not_answered",
];

/** "40 of 100 points, graded by the grader, not reviewed, released". */
export function cellDescription(c: OverviewCell): string {
  const points =
    c.points === null ? "no points yet" : `${formatPoints(c.points)} of ${formatPoints(c.maxPoints)} points`;
  return `${points}, ${CELL_WORDS[c.state].words}${c.released ? ", released" : ""}`;
}
