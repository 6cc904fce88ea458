// Where a volume axis points on the screen after the view's rotation, in the camera's own convention (camera.ts:
// +x right, +y up, the viewer on +z looking down -z). The grader's view-direction criterion, the grading
// dashboard's measurements and the rubric editor's "current view direction" all measure with this one function.
import type { ScreenDirection, View, VolumeAxis } from "@volumevisual/quiz-schema";
import { rotateVector } from "./quat.ts";

export const VOLUME_AXIS_VECTORS: Readonly<Record<VolumeAxis, readonly [number, number, number]>> = {
  "+x": [1, 0, 0],
  "-x": [-1, 0, 0],
  "+y": [0, 1, 0],
  "-y": [0, -1, 0],
  "+z": [0, 0, 1],
  "-z": [0, 0, -1],
};

export const SCREEN_DIRECTION_VECTORS: Readonly<Record<ScreenDirection, readonly [number, number, number]>> = {
  right: [1, 0, 0],
  left: [-1, 0, 0],
  up: [0, 1, 0],
  down: [0, -1, 0],
  "toward-viewer": [0, 0, 1],
  "away-from-viewer": [0, 0, -1],
};

/** Degrees between volume axis `axis`, rotated by the view, and the screen direction `screen`. */
export function axisAngleDeg(rotation: View["rotation"], axis: VolumeAxis, screen: ScreenDirection): number {
  const d = rotateVector(rotation, VOLUME_AXIS_VECTORS[axis]);
  const s = SCREEN_DIRECTION_VECTORS[screen];
  const cos = Math.max(-1, Math.min(1, (d[0] * s[0] + d[1] * s[1] + d[2] * s[2]) / Math.hypot(...d)));
  return (Math.acos(cos) * 180) / Math.PI;
}
