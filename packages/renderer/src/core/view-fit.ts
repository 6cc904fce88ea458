// How much of the panel a view's volume box covers: the box's eight corners projected with the same camera the
// viewer draws with (camera.ts). Pure math, so a data set's default view can be checked without rendering it
// (datasets/src/defaults.test.ts: no default runs off the panel).
import type { View } from "@volumevisual/quiz-schema";
import { cameraMatrices, projectToPixel, type Viewport, type VolumeBox } from "./camera.ts";

export interface PixelBounds {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** The pixel rectangle that holds the whole projected box (corners may lie outside the viewport). */
export function projectedBoxBounds(view: View, box: VolumeBox, viewport: Viewport): PixelBounds {
  const m = cameraMatrices(view, viewport);
  const [hx, hy, hz] = box.halfSize;
  const bounds = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
  for (const sx of [-1, 1])
    for (const sy of [-1, 1])
      for (const sz of [-1, 1]) {
        const [x, y] = projectToPixel(m, viewport, [sx * hx, sy * hy, sz * hz]);
        bounds.left = Math.min(bounds.left, x);
        bounds.right = Math.max(bounds.right, x);
        bounds.top = Math.min(bounds.top, y);
        bounds.bottom = Math.max(bounds.bottom, y);
      }
  return bounds;
}

/** Whether the whole box is drawn inside the viewport, at least `margin` (a fraction of each side) from its edges. */
export function boxFitsViewport(view: View, box: VolumeBox, viewport: Viewport, margin = 0): boolean {
  const b = projectedBoxBounds(view, box, viewport);
  const mx = viewport.width * margin;
  const my = viewport.height * margin;
  return b.left >= mx && b.top >= my && b.right <= viewport.width - mx && b.bottom <= viewport.height - my;
}
