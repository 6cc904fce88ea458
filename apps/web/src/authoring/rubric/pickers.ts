// What the rubric editor's "take from ..." buttons compute from a RenderParams (the question's reference, its
// starting state, or the study workspace an author set up by hand). Each follows the grader's own definition of the
// criterion (apps/api/src/grading/criteria.ts) with the renderer's own math (@volumevisual/renderer/core), so a
// value taken here is the value the grader will measure on the same settings.
import type {
  Box,
  Cutting,
  HexColor,
  ScreenDirection,
  TransferFunction,
  View,
  VolumeAxis,
} from "@volumevisual/quiz-schema";
import { cameraDistanceInRadii, evaluateTransfer, rotateVector } from "@volumevisual/renderer/core";
import { rgbToHex } from "../../lib/color/rgb.ts";

/** Rounds to `digits` decimals, so a taken value reads as an author would type it. */
export const roundTo = (x: number, digits = 3): number => Math.round(x * 10 ** digits) / 10 ** digits;

/** [value - tolerance, value + tolerance], rounded; `floor` keeps the lower bound above a criterion's minimum. */
export function rangeAround(value: number, tolerance: number, floor?: number): { min: number; max: number } {
  const t = Math.abs(tolerance);
  const min = roundTo(value - t);
  return { min: floor !== undefined && min < floor ? floor : min, max: roundTo(value + t) };
}

/** The kept part of the volume as a `cutting-box` criterion's box: the workspace's cutting planes, per axis. */
export function boxFromCutting(c: Cutting): Box {
  return {
    x: [roundTo(c.x[0]), roundTo(c.x[1])],
    y: [roundTo(c.y[0]), roundTo(c.y[1])],
    z: [roundTo(c.z[0]), roundTo(c.z[1])],
  };
}

/** The fraction of the volume the cutting planes keep, as the grader measures it for `maxKeptFraction`. */
export const keptFraction = (c: Cutting): number => (c.x[1] - c.x[0]) * (c.y[1] - c.y[0]) * (c.z[1] - c.z[0]);

/**
 * A `maxKeptFraction` that the given cut passes with room to spare: its kept fraction plus `margin` (10 points of
 * the volume unless told), rounded up to hundredths, at most 1.
 */
export function suggestedMaxKept(c: Cutting, margin = 0.1): number {
  return Math.min(1, Math.ceil(roundTo((keptFraction(c) + margin) * 100, 6)) / 100);
}

/** The transfer function's color at a normalized value, as "#rrggbb": what a `tf-color` criterion compares. */
export function tfColorAt(tf: TransferFunction, value: number): HexColor {
  const [r, g, b] = evaluateTransfer(tf, value);
  return rgbToHex({ r, g, b });
}

/** The opacity statistic a `tf-opacity` criterion checks, over [from, to] (exact for piecewise linear opacity). */
export function opacityStatistic(tf: TransferFunction, from: number, to: number, statistic: "max" | "min" | "mean") {
  const at = (v: number) => evaluateTransfer(tf, v)[3];
  const xs = [from, ...tf.opacityNodes.map((n) => n.value).filter((v) => v > from && v < to), to];
  const ys = xs.map(at);
  if (statistic === "max") return Math.max(...ys);
  if (statistic === "min") return Math.min(...ys);
  if (to === from) return ys[0] ?? 0;
  let area = 0;
  for (let i = 1; i < xs.length; i++) area += ((ys[i - 1]! + ys[i]!) / 2) * (xs[i]! - xs[i - 1]!);
  return area / (to - from);
}

/** What a `view-range` criterion measures: the view's scale, or the camera's distance in bounding-sphere radii. */
export const viewMeasure = (view: View, measure: "scale" | "distance"): number =>
  measure === "scale" ? view.scale : cameraDistanceInRadii(view);

const VOLUME_AXES: Record<VolumeAxis, [number, number, number]> = {
  "+x": [1, 0, 0],
  "-x": [-1, 0, 0],
  "+y": [0, 1, 0],
  "-y": [0, -1, 0],
  "+z": [0, 0, 1],
  "-z": [0, 0, -1],
};
// Camera space as the renderer defines it: +x right, +y up, the viewer on +z looking down -z.
const SCREEN: Record<ScreenDirection, [number, number, number]> = {
  right: [1, 0, 0],
  left: [-1, 0, 0],
  up: [0, 1, 0],
  down: [0, -1, 0],
  "toward-viewer": [0, 0, 1],
  "away-from-viewer": [0, 0, -1],
};

/** Degrees between the rotated volume axis and the screen direction, as the grader measures a view-direction. */
export function axisAngle(rotation: View["rotation"], axis: VolumeAxis, screen: ScreenDirection): number {
  const d = rotateVector(rotation, VOLUME_AXES[axis]);
  const s = SCREEN[screen];
  const cos = Math.max(-1, Math.min(1, (d[0] * s[0] + d[1] * s[1] + d[2] * s[2]) / Math.hypot(...d)));
  return (Math.acos(cos) * 180) / Math.PI;
}

/** The volume axis that points most nearly in `screen` after the view's rotation, and how far off it is. */
export function axisPointing(
  rotation: View["rotation"],
  screen: ScreenDirection,
): { volumeAxis: VolumeAxis; angleDeg: number } {
  let best: { volumeAxis: VolumeAxis; angleDeg: number } = { volumeAxis: "+x", angleDeg: Infinity };
  for (const axis of Object.keys(VOLUME_AXES) as VolumeAxis[]) {
    const angleDeg = axisAngle(rotation, axis, screen);
    if (angleDeg < best.angleDeg - 1e-9) best = { volumeAxis: axis, angleDeg };
  }
  return best;
}

/** The screen direction a volume axis points most nearly in after the view's rotation, and how far off it is. */
export function screenOf(rotation: View["rotation"], axis: VolumeAxis): { screen: ScreenDirection; angleDeg: number } {
  let best: { screen: ScreenDirection; angleDeg: number } = { screen: "up", angleDeg: Infinity };
  for (const screen of Object.keys(SCREEN) as ScreenDirection[]) {
    const angleDeg = axisAngle(rotation, axis, screen);
    if (angleDeg < best.angleDeg - 1e-9) best = { screen, angleDeg };
  }
  return best;
}
