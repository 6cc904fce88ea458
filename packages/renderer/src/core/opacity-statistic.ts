// The highest, lowest or average opacity of a transfer function over a range of normalized values: what the
// grader's tf-opacity criterion checks, the grading dashboard shows and the rubric editor proposes.
import type { TransferFunction } from "@volumevisual/quiz-schema";
import { evaluateTransfer } from "./transfer-table.ts";

export function opacityStatistic(
  tf: TransferFunction,
  from: number,
  to: number,
  statistic: "max" | "min" | "mean",
): number {
  const at = (v: number) => evaluateTransfer(tf, v)[3];
  // Opacity is piecewise linear: its extremes lie at the range's ends or at nodes, and its mean is exact by
  // trapezoids between those points.
  const xs = [from, ...tf.opacityNodes.map((n) => n.value).filter((v) => v > from && v < to), to];
  const ys = xs.map(at);
  if (statistic === "max") return Math.max(...ys);
  if (statistic === "min") return Math.min(...ys);
  if (to === from) return ys[0] ?? 0;
  let area = 0;
  for (let i = 1; i < xs.length; i++) area += ((ys[i - 1]! + ys[i]!) / 2) * (xs[i]! - xs[i - 1]!);
  return area / (to - from);
}
