// Difficulty against discrimination: each question a point at its facility index (x, percent) and discrimination
// index (y, percent), Moodle's flag of a discriminative efficiency below 15% drawn as a different mark (a triangle)
// and named in words, so the flag is not carried by color alone. Questions without a discrimination index (every
// mark the same) are listed, not drawn.
import { scaleLinear } from "d3";
import type { QuestionStatistics } from "@volumevisual/quiz-schema";
import { questionLabel } from "../tables/paper-tables.ts";

/** Moodle's threshold for a low discriminative efficiency, in percent. */
export const LOW_DE = 15;

export const isLowDe = (q: Pick<QuestionStatistics, "discriminativeEfficiency" | "flags">) =>
  q.flags.includes("low-discriminative-efficiency") ||
  (q.discriminativeEfficiency !== null && q.discriminativeEfficiency < LOW_DE);

export interface ScatterPoint {
  label: string;
  cx: number;
  cy: number;
  facility: number;
  discrimination: number;
  lowDe: boolean;
}

export interface ScatterLayout {
  width: number;
  height: number;
  left: number;
  right: number;
  top: number;
  baseY: number;
  zeroY: number;
  points: ScatterPoint[];
  /** Questions with no point: no facility or no discrimination index. */
  notDrawn: string[];
  xTicks: { x: number; label: string }[];
  yTicks: { y: number; label: string }[];
}

export function scatterLayout(
  questions: readonly QuestionStatistics[],
  {
    width = 480,
    height = 320,
    left = 44,
    bottom = 36,
    top = 10,
    right = 16,
  }: { width?: number; height?: number; left?: number; bottom?: number; top?: number; right?: number } = {},
): ScatterLayout {
  const baseY = height - bottom;
  const drawn = questions
    .map((q, i) => ({ q, label: questionLabel(i) }))
    .filter(({ q }) => q.facility !== null && q.discrimination !== null);
  const lowest = Math.min(0, ...drawn.map(({ q }) => q.discrimination!));
  const x = scaleLinear()
    .domain([0, 100])
    .range([left, width - right]);
  const y = scaleLinear()
    .domain([Math.floor(lowest / 25) * 25, 100])
    .range([baseY, top]);
  return {
    width,
    height,
    left,
    right: width - right,
    top,
    baseY,
    zeroY: y(0),
    points: drawn.map(({ q, label }) => ({
      label,
      cx: x(q.facility!),
      cy: y(q.discrimination!),
      facility: q.facility!,
      discrimination: q.discrimination!,
      lowDe: isLowDe(q),
    })),
    notDrawn: questions
      .map((q, i) => ({ q, label: questionLabel(i) }))
      .filter(({ q }) => q.facility === null || q.discrimination === null)
      .map(({ label }) => label),
    xTicks: [0, 25, 50, 75, 100].map((v) => ({ x: x(v), label: `${v}%` })),
    yTicks: y.ticks(5).map((v) => ({ y: y(v), label: `${v}%` })),
  };
}
