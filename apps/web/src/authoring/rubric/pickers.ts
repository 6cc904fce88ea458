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
import {
  SCREEN_DIRECTION_VECTORS,
  VOLUME_AXIS_VECTORS,
  axisAngleDeg,
  cameraDistanceInRadii,
  evaluateTransfer,
  opacityStatistic,
} from "@volumevisual/renderer/core";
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

/** The opacity statistic a `tf-opacity` criterion checks, over [from, to] (renderer core, as the grader measures). */
export { opacityStatistic };

/** What a `view-range` criterion measures: the view's scale, or the camera's distance in bounding-sphere radii. */
export const viewMeasure = (view: View, measure: "scale" | "distance"): number =>
  measure === "scale" ? view.scale : cameraDistanceInRadii(view);

/** Degrees between the rotated volume axis and the screen direction, as the grader measures a view-direction. */
export const axisAngle = axisAngleDeg;

/** The volume axis that points most nearly in `screen` after the view's rotation, and how far off it is. */
export function axisPointing(
  rotation: View["rotation"],
  screen: ScreenDirection,
): { volumeAxis: VolumeAxis; angleDeg: number } {
  let best: { volumeAxis: VolumeAxis; angleDeg: number } = { volumeAxis: "+x", angleDeg: Infinity };
  for (const axis of Object.keys(VOLUME_AXIS_VECTORS) as VolumeAxis[]) {
    const angleDeg = axisAngle(rotation, axis, screen);
    if (angleDeg < best.angleDeg - 1e-9) best = { volumeAxis: axis, angleDeg };
  }
  return best;
}

/** The screen direction a volume axis points most nearly in after the view's rotation, and how far off it is. */
export function screenOf(rotation: View["rotation"], axis: VolumeAxis): { screen: ScreenDirection; angleDeg: number } {
  let best: { screen: ScreenDirection; angleDeg: number } = { screen: "up", angleDeg: Infinity };
  for (const screen of Object.keys(SCREEN_DIRECTION_VECTORS) as ScreenDirection[]) {
    const angleDeg = axisAngle(rotation, axis, screen);
    if (angleDeg < best.angleDeg - 1e-9) best = { screen, angleDeg };
  }
  return best;
}
