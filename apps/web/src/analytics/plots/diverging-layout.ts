// A Likert item's answers as a diverging stacked bar: disagreement left of the neutral midpoint, agreement right,
// "Neutral" split half on each side, so the bar's balance point shows the leaning. Offsets are fractions of the
// item's answers, from -1 (everyone strongly disagrees) to +1, drawn on one shared axis for every item.
import { LIKERT_LABELS } from "@volumevisual/quiz-schema";

export interface DivergingSegment {
  /** 1 (strongly disagree) to 5 (strongly agree): the point as asked, before reverse coding. */
  point: number;
  label: string;
  count: number;
  /** Left edge and width, as fractions of the answers, the midpoint at 0. */
  start: number;
  width: number;
}

/** `counts[k]` answered point k + 1; missing points count 0. */
export function divergingSegments(counts: readonly number[]): DivergingSegment[] {
  const c = [0, 1, 2, 3, 4].map((k) => Math.max(0, counts[k] ?? 0));
  const total = c.reduce((a, b) => a + b, 0);
  if (total === 0) return [];
  const f = c.map((v) => v / total);
  const leftEdge = -(f[0]! + f[1]! + f[2]! / 2);
  let at = leftEdge;
  return c.map((count, k) => {
    const seg = { point: k + 1, label: LIKERT_LABELS[k]!, count, start: at, width: f[k]! };
    at += f[k]!;
    return seg;
  });
}

/** The item's counts in scale order from the report's `counts` (keyed "1".."5"). */
export function likertCounts(counts: readonly { key: string; count: number }[]): number[] {
  return [1, 2, 3, 4, 5].map((p) => counts.find((c) => c.key === String(p))?.count ?? 0);
}
