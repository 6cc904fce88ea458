// The transfer function editor of the study component (paper section 4.2 and Figure 1 (a)-1):
// the color-and-opacity map over the data set's histogram, d3 control points for opacity, color stops on the color
// bar, the isovalue marker, undo and redo. Controlled: it draws `value` and reports each change with an Edit that
// says how the host's history (lib/history) should group it.
import type { TransferFunction } from "@volumevisual/quiz-schema";
import { pointer } from "d3";
import {
  type FocusEvent,
  type KeyboardEvent,
  type MouseEvent,
  useEffect,
  useId,
  useLayoutEffect,
  useMemo,
  useRef,
  useState,
} from "react";
import { useElementSize } from "../../lib/dom/use-element-size.ts";
import { useLatest } from "../../lib/dom/use-latest.ts";
import { LiveRegion, useAnnouncer } from "../../lib/dom/live-region.tsx";
import type { Edit } from "../../lib/history/edit.ts";
import { transferFunctionsEqual } from "../../lib/transfer-function/equals.ts";
import { type DataRange, toNormalized } from "../../lib/transfer-function/normalize.ts";
import { EditorToolbar, REVERSE_COLORS } from "./EditorToolbar.tsx";
import { colorMapById } from "./model/color-maps.ts";
import {
  addInWidestGap,
  applyColorMap,
  moveColorStop,
  moveOpacityPoint,
  moveSelectedToBound,
  nudgeSelected,
  removeSelected,
  reverseColors,
  setSelectedOpacity,
} from "./model/edits.ts";
import { dragTo, grabAt, startGrab } from "./model/gesture.ts";
import { type HistogramScale, histogramHeights } from "./model/histogram.ts";
import { historyKeyAction, pointKeyAction } from "./model/keyboard.ts";
import { computeLayout } from "./model/layout.ts";
import { HIT_RADIUS } from "./model/hit-test.ts";
import { type NodeKind, sameSelection, type TfSelection, validSelection } from "./model/selection.ts";
import { MapPainter } from "./map-painter.ts";
import { paintHistogram } from "./paint-histogram.ts";
import { PointReadout } from "./PointReadout.tsx";
import { renderAxis, renderFrame, renderIsoMarker } from "./render-axis.ts";
import {
  colorStopText,
  opacityPointText,
  renderColorStops,
  renderCurve,
  renderOpacityPoints,
} from "./render-points.ts";
import type { TransferFunctionEditorProps } from "./types.ts";
import { type DragHandlers, useEditorDrag } from "./use-editor-drag.ts";
import "./transfer-function-editor.css";

const NAMES: Record<NodeKind, string> = { opacity: "opacity point", color: "color stop" };
const capital = (s: string) => s.charAt(0).toUpperCase() + s.slice(1);
/** Arrow keys on one point within a second of each other are one undo step. */
const NUDGE_GROUP_MS = 1000;
/** A double-click that removes the point its first click added leaves no undo step (lib/history). */
const DOUBLE_CLICK_MS = 700;

export function TransferFunctionEditor(props: TransferFunctionEditorProps) {
  const { value, dataRange, selection, disabled = false, label = "Transfer function", unit = "" } = props;
  const [min, max] = dataRange;
  const range = useMemo((): DataRange => [min, max], [min, max]);
  const unitSuffix = unit ? ` ${unit}` : "";
  const selected = validSelection(value, selection);
  const [ownScale, setOwnScale] = useState<HistogramScale>("log");
  const scale = props.histogramScale ?? ownScale;
  const { message, announce } = useAnnouncer();
  const headingId = useId();
  const hintId = useId();

  const plotRef = useRef<HTMLDivElement>(null);
  const histogramCanvas = useRef<HTMLCanvasElement>(null);
  const mapCanvas = useRef<HTMLCanvasElement>(null);
  const svgRef = useRef<SVGSVGElement>(null);
  const frameGroup = useRef<SVGGElement>(null);
  const axisGroup = useRef<SVGGElement>(null);
  const isoGroup = useRef<SVGGElement>(null);
  const curvePath = useRef<SVGPathElement>(null);
  const opacityGroup = useRef<SVGGElement>(null);
  const stopGroup = useRef<SVGGElement>(null);
  const size = useElementSize(plotRef);
  const layout = useMemo(() => (size ? computeLayout(size.width, size.height) : null), [size]);

  // The function as last emitted: drag events can outrun the host's re-render, and each move must build on the last.
  const working = useRef(value);
  useLayoutEffect(() => {
    working.current = value;
  }, [value]);
  const pendingFocus = useRef<TfSelection>(null);
  const lastInsert = useRef<{ kind: NodeKind; index: number; key: string; at: number } | null>(null);

  const emit = (next: TransferFunction, edit: Edit) => {
    if (transferFunctionsEqual(next, working.current)) return false;
    working.current = next;
    props.onChange(next, edit);
    return true;
  };
  const pointElement = (target: NonNullable<TfSelection>) =>
    (target.kind === "opacity" ? opacityGroup : stopGroup).current?.querySelector<SVGElement>(
      `[data-index="${target.index}"]`,
    ) ?? null;
  /** Selects `next`; with `focus`, moves keyboard focus to it once it is drawn ("later": after this change). */
  const choose = (next: TfSelection, focus: "now" | "later" | false = false) => {
    if (focus === "later") pendingFocus.current = next;
    if (focus === "now" && next) pointElement(next)?.focus({ preventScroll: true });
    if (!sameSelection(next, selection)) props.onSelectionChange(next);
  };
  const describe = (tf: TransferFunction, kind: NodeKind, index: number) => {
    const opacityNode = kind === "opacity" ? tf.opacityNodes[index] : undefined;
    const colorNode = kind === "color" ? tf.colorNodes[index] : undefined;
    if (opacityNode) return opacityPointText(opacityNode, range, unitSuffix);
    return colorNode ? colorStopText(colorNode, range, unitSuffix) : "";
  };
  const remove = (target: NonNullable<TfSelection>, edit?: Partial<Edit>) => {
    const done = removeSelected(working.current, target);
    if (!done) {
      announce(`The last ${NAMES[target.kind]} cannot be removed`);
      return;
    }
    emit(done.tf, { label: `Remove ${NAMES[target.kind]}`, ...edit });
    choose(done.selection, "later");
    announce(`${capital(NAMES[target.kind])} removed`);
  };
  const undo = () => {
    if (disabled || !props.history.canUndo) return;
    const what = props.history.undoLabel;
    props.history.onUndo();
    announce(what ? `Undone: ${what}` : "Undone");
  };
  const redo = () => {
    if (disabled || !props.history.canRedo) return;
    const what = props.history.redoLabel;
    props.history.onRedo();
    announce(what ? `Redone: ${what}` : "Redone");
  };

  const dragHandlers = useLatest<DragHandlers>({
    grab: (x, y, radius) => (disabled || !layout ? null : grabAt(working.current, layout, x, y, radius, selected)),
    start: (subject) => {
      if (!layout) return;
      const started = startGrab(working.current, subject, layout);
      if (!started) {
        announce(`No more ${NAMES[subject.kind]}s can be added`);
        subject.index = -1;
        return;
      }
      subject.index = started.index;
      const grabbed = { kind: subject.kind, index: started.index };
      if (subject.insert) {
        emit(started.tf, { label: `Add ${NAMES[subject.kind]}`, coalesceKey: subject.key });
        lastInsert.current = { ...grabbed, key: subject.key, at: performance.now() };
        choose(grabbed, "later");
      } else choose(grabbed, "now");
    },
    move: (subject, x, y) => {
      if (!layout || subject.index < 0) return;
      const next = dragTo(working.current, subject.kind, subject.index, layout, x, y);
      if (emit(next, { label: `Move ${NAMES[subject.kind]}`, coalesceKey: subject.key })) subject.moved = true;
    },
    end: (subject) => {
      if (subject.index < 0 || !(subject.moved || subject.insert)) return;
      const verb = subject.insert ? "added" : "moved";
      announce(`${capital(NAMES[subject.kind])} ${verb}: ${describe(working.current, subject.kind, subject.index)}`);
    },
  });
  useEditorDrag(svgRef, dragHandlers);

  const onDoubleClick = (e: MouseEvent<SVGSVGElement>) => {
    if (disabled || !layout || !svgRef.current) return;
    const [x, y] = pointer(e.nativeEvent, svgRef.current);
    const hit = grabAt(working.current, layout, x, y, HIT_RADIUS.mouse, selected, false);
    if (!hit) return;
    const recent = lastInsert.current;
    const undoesInsert =
      recent?.kind === hit.kind && recent.index === hit.index && performance.now() - recent.at < DOUBLE_CLICK_MS;
    remove({ kind: hit.kind, index: hit.index }, undoesInsert ? { coalesceKey: recent.key } : {});
  };

  const onPointKeyDown = (e: KeyboardEvent<SVGSVGElement>) => {
    const target = e.target as Element;
    const kind = target.getAttribute("data-kind");
    if (disabled || (kind !== "opacity" && kind !== "color")) return;
    const action = pointKeyAction(kind, e);
    if (!action) return;
    e.preventDefault();
    const point = { kind, index: Number(target.getAttribute("data-index")) } as const;
    const nudge: Edit = {
      label: `Move ${NAMES[kind]}`,
      coalesceKey: `nudge-${kind}-${point.index}`,
      coalesceWithinMs: NUDGE_GROUP_MS,
    };
    const tf = working.current;
    if (action.type !== "deselect") choose(point);
    if (action.type === "nudge") emit(nudgeSelected(tf, point, action.dValue, action.dOpacity), nudge);
    else if (action.type === "opacity") emit(setSelectedOpacity(tf, point.index, action.opacity), nudge);
    else if (action.type === "bound") emit(moveSelectedToBound(tf, point, action.which), nudge);
    else if (action.type === "remove") remove(point);
    else choose(null);
  };

  const onFocus = (e: FocusEvent<SVGSVGElement>) => {
    if (disabled) return;
    const kind = e.target.getAttribute("data-kind");
    if (kind === "opacity" || kind === "color") choose({ kind, index: Number(e.target.getAttribute("data-index")) });
  };

  const onRootKeyDown = (e: KeyboardEvent<HTMLElement>) => {
    const action = historyKeyAction(e);
    // Text fields keep their own undo.
    if (!action || (e.target as HTMLElement).closest("input, textarea, select")) return;
    e.preventDefault();
    if (action === "undo") undo();
    else redo();
  };

  const add = (kind: NodeKind) => {
    const done = addInWidestGap(working.current, kind);
    if (!done) {
      announce(`No more ${NAMES[kind]}s can be added`);
      return;
    }
    emit(done.tf, { label: `Add ${NAMES[kind]}` });
    choose({ kind, index: done.index }, "later");
    announce(`${capital(NAMES[kind])} added: ${describe(done.tf, kind, done.index)}`);
  };

  const applyPreset = (id: string) => {
    if (id === REVERSE_COLORS) {
      emit(reverseColors(working.current), { label: "Reverse colors" });
      announce("Colors reversed");
      return;
    }
    const map = colorMapById(id);
    if (!map) return;
    if (selected?.kind === "color") choose(null);
    emit(applyColorMap(working.current, map.nodes), { label: `Apply ${map.name}` });
    announce(`Color map ${map.name} applied`);
  };

  const commitValue = (dataValue: number) => {
    if (!selected) return;
    const t = toNormalized(dataValue, range);
    const tf = working.current;
    const node = selected.kind === "opacity" ? tf.opacityNodes[selected.index] : undefined;
    const next = node ? moveOpacityPoint(tf, selected.index, t, node.opacity) : moveColorStop(tf, selected.index, t);
    emit(next, { label: `Move ${NAMES[selected.kind]}` });
  };
  const commitOpacity = (opacity: number) => {
    if (selected?.kind === "opacity")
      emit(setSelectedOpacity(working.current, selected.index, opacity), { label: "Set opacity" });
  };

  // A selection that the function no longer has (undo, another data set) is cleared in the host too.
  const { onSelectionChange } = props;
  useEffect(() => {
    if (selection !== null && selected === null) onSelectionChange(null);
  }, [selection, selected, onSelectionChange]);

  useEffect(() => {
    const canvas = histogramCanvas.current;
    if (!canvas || !size || !layout) return;
    const counts = props.histogram ?? [];
    paintHistogram(
      canvas,
      size,
      layout,
      histogramHeights(counts, scale, new Float32Array(counts.length)),
      counts.length,
    );
  }, [props.histogram, scale, size, layout]);

  const painter = useMemo(() => (typeof document === "undefined" ? null : new MapPainter()), []);
  useEffect(() => {
    if (mapCanvas.current && size && layout) painter?.paint(mapCanvas.current, size, layout, value);
  }, [painter, value, size, layout]);

  useLayoutEffect(() => {
    if (!layout || !frameGroup.current || !axisGroup.current) return;
    renderFrame(frameGroup.current, layout);
    renderAxis(axisGroup.current, layout, range);
  }, [layout, range]);

  const isovalue = props.isovalue ?? null;
  useLayoutEffect(() => {
    if (layout && isoGroup.current) renderIsoMarker(isoGroup.current, layout, value, isovalue, range, unitSuffix);
  }, [layout, value, isovalue, range, unitSuffix]);

  useLayoutEffect(() => {
    if (!layout || !curvePath.current || !opacityGroup.current || !stopGroup.current) return;
    const view = { tf: value, layout, selection: selected, range, unitSuffix, disabled };
    renderCurve(curvePath.current, view);
    renderOpacityPoints(opacityGroup.current, view);
    renderColorStops(stopGroup.current, view);
    const focus = pendingFocus.current;
    pendingFocus.current = null;
    if (focus) {
      const group = focus.kind === "opacity" ? opacityGroup.current : stopGroup.current;
      group.querySelector<SVGElement>(`[data-index="${focus.index}"]`)?.focus({ preventScroll: true });
    }
  }, [value, layout, selected, range, unitSuffix, disabled]);

  const setScale = (next: HistogramScale) => {
    setOwnScale(next);
    props.onHistogramScaleChange?.(next);
  };

  return (
    <section
      className="vv-tf"
      aria-labelledby={headingId}
      aria-disabled={disabled || undefined}
      onKeyDown={onRootKeyDown}
    >
      <header className="vv-tf__header">
        <h2 id={headingId} className="vv-tf__title">
          {label}
        </h2>
        <EditorToolbar
          history={props.history}
          onUndo={undo}
          onRedo={redo}
          onAddPoint={() => add("opacity")}
          onAddStop={() => add("color")}
          deleteLabel={selected ? (selected.kind === "opacity" ? "Delete point" : "Delete color stop") : null}
          onDelete={() => selected && remove(selected)}
          scale={scale}
          onScaleChange={setScale}
          hasHistogram={(props.histogram?.length ?? 0) > 0}
          onColorMap={applyPreset}
          disabled={disabled}
        />
      </header>
      <div className="vv-tf__plot" ref={plotRef}>
        <canvas ref={histogramCanvas} className="vv-tf__layer" aria-hidden="true" />
        <canvas ref={mapCanvas} className="vv-tf__layer" aria-hidden="true" />
        <svg
          ref={svgRef}
          className="vv-tf__layer vv-tf__svg"
          width={size?.width ?? 0}
          height={size?.height ?? 0}
          role="group"
          aria-label="Opacity points and color stops"
          aria-describedby={hintId}
          onKeyDown={onPointKeyDown}
          onFocus={onFocus}
          onDoubleClick={onDoubleClick}
        >
          <g ref={frameGroup} aria-hidden="true" />
          <g ref={axisGroup} className="vv-tf__axis" aria-hidden="true" />
          <path ref={curvePath} className="vv-tf__curve" aria-hidden="true" />
          <g ref={isoGroup} className="vv-tf__iso" />
          <g ref={stopGroup} />
          <g ref={opacityGroup} />
        </svg>
      </div>
      <p id={hintId} className="vv-tf__hint">
        Click to add a point (on the bars: a color stop) · drag to move · double-click or Delete to remove · arrow keys
        nudge, Shift for bigger steps. Bars: color, and color times opacity over a checkerboard.
      </p>
      <PointReadout
        tf={value}
        selection={selected}
        range={range}
        unit={unit}
        disabled={disabled}
        onValue={commitValue}
        onOpacity={commitOpacity}
      />
      <LiveRegion message={message} />
    </section>
  );
}
