// The score histogram (TestStatisticsSchema.histogram: equal bins of percent of the maximum) as bars on a count
// axis from 0, one small plot per group with the same bins, so groups compare by shape.
import { scaleBand, scaleLinear } from "d3";

export interface HistogramBar {
  x: number;
  y: number;
  width: number;
  height: number;
  count: number;
  /** "90-100%". */
  label: string;
}

export interface HistogramLayout {
  width: number;
  height: number;
  baseY: number;
  bars: HistogramBar[];
  yTicks: { y: number; label: string }[];
}

export const binLabel = (b: { from: number; to: number }) => `${Math.round(b.from)}-${Math.round(b.to)}%`;

export function histogramLayout(
  bins: readonly { from: number; to: number; count: number }[],
  {
    width = 320,
    height = 160,
    left = 32,
    bottom = 28,
    top = 8,
    maxCount,
  }: { width?: number; height?: number; left?: number; bottom?: number; top?: number; maxCount?: number } = {},
): HistogramLayout {
  const baseY = height - bottom;
  const top_ = Math.max(1, maxCount ?? Math.max(0, ...bins.map((b) => b.count)));
  const x = scaleBand<number>()
    .domain(bins.map((_, i) => i))
    .range([left, width - 4])
    .padding(0.1);
  const y = scaleLinear().domain([0, top_]).nice(4).range([baseY, top]);
  return {
    width,
    height,
    baseY,
    bars: bins.map((b, i) => ({
      x: x(i) ?? left,
      y: y(b.count),
      width: x.bandwidth(),
      height: baseY - y(b.count),
      count: b.count,
      label: binLabel(b),
    })),
    yTicks: y
      .ticks(4)
      .filter(Number.isInteger)
      .map((v) => ({ y: y(v), label: String(v) })),
  };
}
