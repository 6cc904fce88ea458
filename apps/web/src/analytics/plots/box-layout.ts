// Students' cutting planes as intervals per axis: one thin bar per student per axis (the kept part from min to
// max, 0-1 of the volume), the criterion's target box a band behind them and the reference's kept range a line
// pair. Students are in the same order on every axis, so one row across the three panels is one student. The
// sentence says how many keep the target as the criterion's mode asks (enclose: the kept box contains it on every
// axis; exclude: the kept box misses it on at least one axis).
import type { ParameterDistribution } from "@volumevisual/quiz-schema";
import { scaleLinear } from "d3";

type CuttingBox = Extract<ParameterDistribution, { kind: "cutting-box" }>;
type Box = CuttingBox["values"][number];
export const AXES = ["x", "y", "z"] as const;

export function meetsTarget(box: Box, target: NonNullable<CuttingBox["target"]>): boolean {
  const contains = AXES.every((a) => box[a][0] <= target.box[a][0] && box[a][1] >= target.box[a][1]);
  const overlaps = AXES.every((a) => box[a][0] < target.box[a][1] && box[a][1] > target.box[a][0]);
  return target.mode === "enclose" ? contains : !overlaps;
}

export interface BoxPanel {
  axis: (typeof AXES)[number];
  x0: number;
  /** Kept intervals, one per student, in pixels within the panel. */
  bars: { y: number; x1: number; x2: number; meets: boolean | null }[];
  target: { x1: number; x2: number } | null;
  reference: { x1: number; x2: number } | null;
}

export interface BoxLayout {
  width: number;
  height: number;
  panelWidth: number;
  barHeight: number;
  top: number;
  panels: BoxPanel[];
  meeting: number | null;
}

export function boxLayout(d: CuttingBox, { width = 600, top = 18, gap = 16, maxHeight = 220 } = {}): BoxLayout {
  const n = d.values.length;
  const panelWidth = (width - gap * 2) / 3;
  const barHeight = n === 0 ? 0 : Math.max(0.5, Math.min(6, maxHeight / n));
  const height = top + Math.max(20, barHeight * n) + 20;
  const meets = d.values.map((b) => (d.target ? meetsTarget(b, d.target) : null));
  return {
    width,
    height,
    panelWidth,
    barHeight,
    top,
    panels: AXES.map((axis, i) => {
      const x0 = i * (panelWidth + gap);
      const x = scaleLinear()
        .domain([0, 1])
        .range([x0, x0 + panelWidth]);
      return {
        axis,
        x0,
        bars: d.values.map((b, k) => ({
          y: top + k * barHeight,
          x1: x(b[axis][0]),
          x2: x(b[axis][1]),
          meets: meets[k]!,
        })),
        target: d.target ? { x1: x(d.target.box[axis][0]), x2: x(d.target.box[axis][1]) } : null,
        reference: d.reference ? { x1: x(d.reference[axis][0]), x2: x(d.reference[axis][1]) } : null,
      };
    }),
    meeting: d.target ? meets.filter(Boolean).length : null,
  };
}
