// Students' transfer-function colors at a criterion's value, ordered by how far each is from the target (plain
// RGB distance, 0-1 of the largest possible), so the swatches read from "like the target" to "far off".
import { hexToRgb } from "../../lib/color/index.ts";

export function rgbDistance(a: string, b: string): number {
  const p = hexToRgb(a);
  const q = hexToRgb(b);
  return Math.hypot(p.r - q.r, p.g - q.g, p.b - q.b) / Math.sqrt(3);
}

export function swatchOrder(values: readonly string[], target: string): { color: string; distance: number }[] {
  return values
    .map((color) => ({ color, distance: rgbDistance(color, target) }))
    .sort((a, b) => a.distance - b.distance || (a.color < b.color ? -1 : a.color > b.color ? 1 : 0));
}
