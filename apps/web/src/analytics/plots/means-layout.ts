// Per-question means with error bars by group: for each question a cluster of points, one per group, each with a
// bar of ± one population SD (the paper's). Scores are percent of the question's points on a 0-100 axis; a bar
// that would leave it is cut at the axis and marked as cut, so that 70 ± 45.83 does not draw past 100.
import { scaleBand, scaleLinear } from "d3";
import type { GroupStatistics } from "@volumevisual/quiz-schema";
import { toPercent } from "../format.ts";
import { questionLabel } from "../tables/paper-tables.ts";

export interface MeanPoint {
  group: string;
  groupIndex: number;
  question: string;
  cx: number;
  cy: number;
  /** Top and bottom of the error bar, in pixels. */
  yHigh: number;
  yLow: number;
  /** The bar reaches past 100 or below 0 and was cut there. */
  cutHigh: boolean;
  cutLow: boolean;
  mean: number;
  sd: number;
}

export interface MeansLayout {
  width: number;
  height: number;
  baseY: number;
  top: number;
  columns: { label: string; x: number }[];
  points: MeanPoint[];
  yTicks: { y: number; label: string }[];
}

export function meansLayout(
  groups: readonly GroupStatistics[],
  {
    width = 900,
    height = 260,
    left = 36,
    bottom = 28,
    top = 10,
  }: { width?: number; height?: number; left?: number; bottom?: number; top?: number } = {},
): MeansLayout {
  const count = groups[0]?.questions.length ?? 0;
  const baseY = height - bottom;
  const x = scaleBand<number>()
    .domain(Array.from({ length: count }, (_, i) => i))
    .range([left, width - 4])
    .padding(0.2);
  const inner = scaleBand<number>()
    .domain(groups.map((_, i) => i))
    .range([0, x.bandwidth()])
    .padding(0.2);
  const y = scaleLinear().domain([0, 100]).range([baseY, top]);
  const points: MeanPoint[] = [];
  groups.forEach((g, gi) =>
    g.questions.forEach((q, qi) => {
      const mean = q.meanPercent;
      if (mean === null) return;
      const sd = toPercent(q.sdPopulation, q.maxPoints) ?? 0;
      const hi = mean + sd;
      const lo = mean - sd;
      points.push({
        group: g.label,
        groupIndex: gi,
        question: questionLabel(qi),
        cx: (x(qi) ?? left) + (inner(gi) ?? 0) + inner.bandwidth() / 2,
        cy: y(mean),
        yHigh: y(Math.min(100, hi)),
        yLow: y(Math.max(0, lo)),
        cutHigh: hi > 100,
        cutLow: lo < 0,
        mean,
        sd,
      });
    }),
  );
  return {
    width,
    height,
    baseY,
    top,
    columns: Array.from({ length: count }, (_, i) => ({
      label: questionLabel(i),
      x: (x(i) ?? left) + x.bandwidth() / 2,
    })),
    points,
    yTicks: [0, 25, 50, 75, 100].map((v) => ({ y: y(v), label: String(v) })),
  };
}
