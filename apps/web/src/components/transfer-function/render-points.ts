// The control points, drawn and kept in step with the function by d3 joins (paper section 4.2: "control points on
// the map are rendered by D3.js"). Each point is a focusable role="slider" whose value text reads in data units,
// so keyboard and screen reader users get what the pointer gets. Points are keyed by index: a
// drag never reorders nodes (model/nodes.ts), so the focused element keeps naming the node being moved.
import type { ColorNode, OpacityNode, TransferFunction } from "@volumevisual/quiz-schema";
import { line, select } from "d3";
import { contrastingInk } from "../../lib/color/luminance.ts";
import { hexToRgb } from "../../lib/color/rgb.ts";
import { type DataRange, toDataValue } from "../../lib/transfer-function/normalize.ts";
import { opacityCurve } from "./model/curve.ts";
import { formatDataValue, formatOpacity } from "./model/format.ts";
import { colorBarMiddle, type EditorLayout, opacityToY, valueToX } from "./model/layout.ts";
import type { TfSelection } from "./model/selection.ts";

export const POINT_RADIUS = 6;
export const STOP_RADIUS = 7;

export interface PointsView {
  tf: TransferFunction;
  layout: EditorLayout;
  selection: TfSelection;
  range: DataRange;
  /** Appended to data values, e.g. " HU"; "" for none. */
  unitSuffix: string;
  disabled: boolean;
}

/** "value 120.5 HU, opacity 0.35": what a point's slider announces. */
export function opacityPointText(node: OpacityNode, range: DataRange, unitSuffix: string): string {
  return `value ${formatDataValue(toDataValue(node.value, range), range)}${unitSuffix}, opacity ${formatOpacity(node.opacity)}`;
}

/** "value 120.5 HU, color #ff8800". */
export function colorStopText(node: ColorNode, range: DataRange, unitSuffix: string): string {
  return `value ${formatDataValue(toDataValue(node.value, range), range)}${unitSuffix}, color ${node.color}`;
}

export function renderCurve(path: SVGPathElement, { tf, layout }: PointsView): void {
  select(path).attr("d", line()(opacityCurve(tf.opacityNodes, layout)) ?? "");
}

export function renderOpacityPoints(group: SVGGElement, view: PointsView): void {
  const { tf, layout: l, selection, range, unitSuffix, disabled } = view;
  const count = tf.opacityNodes.length;
  select(group)
    .selectAll<SVGCircleElement, OpacityNode>("circle")
    .data(tf.opacityNodes)
    .join((enter) =>
      enter
        .append("circle")
        .attr("class", "vv-tf__point")
        .attr("role", "slider")
        .attr("data-kind", "opacity")
        .attr("aria-valuemin", 0)
        .attr("aria-valuemax", 1)
        .attr("aria-orientation", "vertical"),
    )
    .attr("data-index", (_, i) => i)
    .attr("cx", (d) => valueToX(l, d.value))
    .attr("cy", (d) => opacityToY(l, d.opacity))
    .attr("r", POINT_RADIUS)
    .attr("tabindex", disabled ? null : 0)
    .attr("aria-disabled", disabled ? "true" : null)
    .attr("aria-label", (_, i) => `Opacity point ${i + 1} of ${count}`)
    .attr("aria-valuenow", (d) => d.opacity)
    .attr("aria-valuetext", (d) => opacityPointText(d, range, unitSuffix))
    .classed("is-selected", (_, i) => selection?.kind === "opacity" && selection.index === i);
}

export function renderColorStops(group: SVGGElement, view: PointsView): void {
  const { tf, layout: l, selection, range, unitSuffix, disabled } = view;
  const count = tf.colorNodes.length;
  const [min, max] = range;
  select(group)
    .selectAll<SVGCircleElement, ColorNode>("circle")
    .data(tf.colorNodes)
    .join((enter) =>
      enter
        .append("circle")
        .attr("class", "vv-tf__stop")
        .attr("role", "slider")
        .attr("data-kind", "color")
        .attr("aria-orientation", "horizontal"),
    )
    .attr("data-index", (_, i) => i)
    .attr("cx", (d) => valueToX(l, d.value))
    .attr("cy", colorBarMiddle(l))
    .attr("r", STOP_RADIUS)
    .attr("fill", (d) => d.color)
    // The ring contrasts with the stop's own color, so a black stop on a black bar still shows.
    .attr("stroke", (d) => (contrastingInk(hexToRgb(d.color)) === "#000000" ? "#111418" : "#f4f6fa"))
    .attr("tabindex", disabled ? null : 0)
    .attr("aria-disabled", disabled ? "true" : null)
    .attr("aria-label", (_, i) => `Color stop ${i + 1} of ${count}`)
    .attr("aria-valuemin", min)
    .attr("aria-valuemax", max)
    .attr("aria-valuenow", (d) => toDataValue(d.value, range))
    .attr("aria-valuetext", (d) => colorStopText(d, range, unitSuffix))
    .classed("is-selected", (_, i) => selection?.kind === "color" && selection.index === i);
}
