// The last hour's grading times as a plot (GradingStatusSchema.lastHour, packages/quiz-schema/src/api/grading.ts):
// one horizontal bar per phase, solid to the median (p50) and lighter on to the 95th percentile, on one shared
// linear axis from 0 so that phases compare by length. The maximum is left off the axis (one stuck job would
// squash every bar) and said in the plot's text alternative instead.
import type { GradingStatus } from "@volumevisual/quiz-schema";
import { scaleLinear } from "d3";
import { formatMs } from "../../lib/format/numbers.ts";

type LastHour = NonNullable<GradingStatus["lastHour"]>;
export type Phase = keyof LastHour;

export const PHASES: readonly { key: Phase; label: string }[] = [
  { key: "wait", label: "Waiting in the queue" },
  { key: "render", label: "Rendering" },
  { key: "score", label: "Scoring" },
  { key: "total", label: "Total per answer" },
];

export interface TimingRow {
  key: Phase;
  label: string;
  /** "p50 1.2 s · p95 3.4 s". */
  values: string;
  /** Vertical center of the row's bar. */
  y: number;
  x0: number;
  x50: number;
  x95: number;
}

export interface TimingsLayout {
  width: number;
  height: number;
  barHeight: number;
  plotLeft: number;
  plotRight: number;
  axisY: number;
  rows: TimingRow[];
  ticks: { x: number; label: string }[];
  /** The whole plot in one sentence, for its text alternative. */
  summary: string;
}

export function timingsLayout(
  lastHour: LastHour,
  { width = 560, labelWidth = 170, rowHeight = 38, barHeight = 14, axisHeight = 24, right = 16 } = {},
): TimingsLayout {
  const plotLeft = labelWidth;
  const plotRight = width - right;
  const top = Math.max(...PHASES.map((p) => lastHour[p.key].p95), 1);
  const x = scaleLinear().domain([0, top]).nice(5).range([plotLeft, plotRight]).clamp(true);
  const rows = PHASES.map((p, i) => {
    const t = lastHour[p.key];
    return {
      key: p.key,
      label: p.label,
      values: `p50 ${formatMs(t.p50)} · p95 ${formatMs(t.p95)}`,
      y: i * rowHeight + rowHeight / 2,
      x0: x(0),
      x50: x(t.p50),
      x95: x(Math.max(t.p95, t.p50)),
    };
  });
  const axisY = PHASES.length * rowHeight + 4;
  const summary = PHASES.map((p) => {
    const t = lastHour[p.key];
    return `${p.label}: half within ${formatMs(t.p50)}, 95% within ${formatMs(t.p95)}, longest ${formatMs(t.max)}`;
  }).join("; ");
  return {
    width,
    height: axisY + axisHeight,
    barHeight,
    plotLeft,
    plotRight,
    axisY,
    rows,
    ticks: x.ticks(5).map((v) => ({ x: x(v), label: formatMs(v) })),
    summary: `${summary}.`,
  };
}
