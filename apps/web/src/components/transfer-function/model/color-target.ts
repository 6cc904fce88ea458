// How the color picker and the editor share one selection: the color picker sets the color of the selected
// control point. A selected color stop is recolored. A selected opacity point has no color of its own:
// picking a color puts a color stop at its value (or recolors the one already there), so either kind of point can
// be given a color and the picker never sits idle while a point is selected.
import type { HexColor, TransferFunction } from "@volumevisual/quiz-schema";
import { colorAt } from "../../../lib/transfer-function/sample.ts";
import { addColorStop, setColorStopColor } from "./edits.ts";
import { type TfSelection, validSelection } from "./selection.ts";

export interface ColorTarget {
  /** The color the picker shows. */
  color: HexColor;
  /** Which point it applies to, for the picker's label. */
  kind: "color" | "opacity";
  index: number;
}

/** What the picker edits for this selection, or null when nothing is selected (the picker then waits). */
export function colorTarget(tf: TransferFunction, selection: TfSelection): ColorTarget | null {
  const valid = validSelection(tf, selection);
  if (!valid) return null;
  if (valid.kind === "color") {
    const stop = tf.colorNodes[valid.index];
    return stop ? { color: stop.color, kind: "color", index: valid.index } : null;
  }
  const point = tf.opacityNodes[valid.index];
  return point ? { color: colorAt(tf, point.value), kind: "opacity", index: valid.index } : null;
}

/**
 * `tf` with `color` applied to the selection; unchanged when nothing is selected or the color stop list is full.
 * The selection itself is unchanged in every case.
 */
export function applyColorToSelection(tf: TransferFunction, selection: TfSelection, color: HexColor): TransferFunction {
  const valid = validSelection(tf, selection);
  if (!valid) return tf;
  if (valid.kind === "color") return setColorStopColor(tf, valid.index, color);
  const point = tf.opacityNodes[valid.index];
  if (!point) return tf;
  const existing = tf.colorNodes.findIndex((n) => n.value === point.value);
  if (existing >= 0) return setColorStopColor(tf, existing, color);
  return addColorStop(tf, point.value, color)?.tf ?? tf;
}
