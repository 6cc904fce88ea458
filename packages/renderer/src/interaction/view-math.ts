// What each gesture does to a view, as pure functions of the view and the panel's size in CSS
// pixels, so that mouse, touch, keyboard and the paper's sliders agree and Node can test them:
//   rotate  a drag turns the volume about its center, about the screen axis perpendicular to the drag (half a
//           turn for a drag across the panel's shorter side), as a virtual trackball does;
//   pan     the volume follows the pointer exactly (its center plane moves with it);
//   zoom    scale changes by a factor, keeping the point under the pointer where it is.
import type { View } from "@volumevisual/quiz-schema";
import { CAMERA_DISTANCE, FIELD_OF_VIEW_DEG, ORTHOGRAPHIC_HALF_SIZE } from "../core/camera.ts";
import { multiplyQuat, normalizeQuat, quatFromAxisAngle } from "../core/quat.ts";

export interface PanelSize {
  width: number;
  height: number;
}

export const SCALE_RANGE = [0.05, 20] as const;
export const TRANSLATE_RANGE = [-2, 2] as const;

const clamp = (x: number, [lo, hi]: readonly [number, number]) => Math.min(hi, Math.max(lo, x));

/** World units on the volume's center plane per CSS pixel, before scaling. */
export function worldPerPixel(view: View, panel: PanelSize): number {
  const half = Math.min(panel.width, panel.height) / 2;
  const extent =
    view.projection === "perspective"
      ? CAMERA_DISTANCE * Math.tan((FIELD_OF_VIEW_DEG * Math.PI) / 360)
      : ORTHOGRAPHIC_HALF_SIZE;
  return extent / half;
}

/** Turns the volume for a drag of (dx, dy) CSS pixels (y down). */
export function rotateByDrag(view: View, dx: number, dy: number, panel: PanelSize): View {
  const distance = Math.hypot(dx, dy);
  if (distance === 0) return view;
  const angle = (Math.PI * distance) / Math.min(panel.width, panel.height);
  return rotateAbout(view, [dy, dx, 0], angle);
}

/** Turns the volume about a screen axis (x right, y up, z towards the viewer) by `angle` radians. */
export function rotateAbout(view: View, axis: readonly [number, number, number], angle: number): View {
  const turn = quatFromAxisAngle(axis, angle);
  return { ...view, rotation: normalizeQuat(multiplyQuat(turn, view.rotation)) };
}

/** Moves the volume with the pointer by (dx, dy) CSS pixels (y down). */
export function panByDrag(view: View, dx: number, dy: number, panel: PanelSize): View {
  const k = worldPerPixel(view, panel) / view.scale;
  return {
    ...view,
    translateX: clamp(view.translateX + dx * k, TRANSLATE_RANGE),
    translateY: clamp(view.translateY - dy * k, TRANSLATE_RANGE),
  };
}

/** Multiplies the scale by `factor`, keeping the point at (x, y) CSS pixels from the panel's top-left in place. */
export function zoomAt(view: View, factor: number, panel: PanelSize, at?: { x: number; y: number }): View {
  const scale = clamp(view.scale * factor, SCALE_RANGE);
  if (scale === view.scale) return view;
  const p = at ?? { x: panel.width / 2, y: panel.height / 2 };
  const w = worldPerPixel(view, panel);
  // The pointer's position on the world plane through the volume's center.
  const cx = (p.x - panel.width / 2) * w;
  const cy = (panel.height / 2 - p.y) * w;
  const k = 1 / scale - 1 / view.scale;
  return {
    ...view,
    scale,
    translateX: clamp(view.translateX + cx * k, TRANSLATE_RANGE),
    translateY: clamp(view.translateY + cy * k, TRANSLATE_RANGE),
  };
}

/** Views straight along the volume's axes: the rotation that turns `axis` towards the viewer, +y or +z up. */
export const AXIS_VIEWS: Record<"+x" | "-x" | "+y" | "-y" | "+z" | "-z", [number, number, number, number]> = {
  "+z": [0, 0, 0, 1],
  "-z": [0, 1, 0, 0],
  "+x": normalizeQuat(quatFromAxisAngle([0, 1, 0], -Math.PI / 2)),
  "-x": normalizeQuat(quatFromAxisAngle([0, 1, 0], Math.PI / 2)),
  "+y": normalizeQuat(quatFromAxisAngle([1, 0, 0], Math.PI / 2)),
  "-y": normalizeQuat(quatFromAxisAngle([1, 0, 0], -Math.PI / 2)),
};
