// The editor's buttons: undo and redo, adding and deleting points without a pointer, the histogram scale, and the
// color map presets. Every control's accessible name is its visible text.
import type { HistogramScale } from "./model/histogram.ts";
import { COLOR_MAPS } from "./model/color-maps.ts";
import type { UndoControls } from "./types.ts";

export const REVERSE_COLORS = "reverse";

export interface EditorToolbarProps {
  history: UndoControls;
  onUndo: () => void;
  onRedo: () => void;
  onAddPoint: () => void;
  onAddStop: () => void;
  /** What Delete removes ("Delete point", "Delete color stop"), or null when nothing removable is selected. */
  deleteLabel: string | null;
  onDelete: () => void;
  scale: HistogramScale;
  onScaleChange: (scale: HistogramScale) => void;
  hasHistogram: boolean;
  /** A COLOR_MAPS id, or REVERSE_COLORS. */
  onColorMap: (id: string) => void;
  disabled: boolean;
}

const shortcut = (label: string | null | undefined, keys: string) => (label ? `${label} (${keys})` : keys);

export function EditorToolbar(props: EditorToolbarProps) {
  const { history, disabled } = props;
  return (
    <div className="vv-tf__toolbar" role="toolbar" aria-label="Transfer function tools">
      <div className="vv-tf__tool-group">
        <button
          type="button"
          className="vv-tf__button"
          onClick={props.onUndo}
          disabled={disabled || !history.canUndo}
          title={shortcut(history.undoLabel && `Undo ${history.undoLabel.toLowerCase()}`, "Ctrl+Z")}
          aria-keyshortcuts="Control+Z Meta+Z"
        >
          Undo
        </button>
        <button
          type="button"
          className="vv-tf__button"
          onClick={props.onRedo}
          disabled={disabled || !history.canRedo}
          title={shortcut(history.redoLabel && `Redo ${history.redoLabel.toLowerCase()}`, "Ctrl+Shift+Z")}
          aria-keyshortcuts="Control+Shift+Z Meta+Shift+Z Control+Y"
        >
          Redo
        </button>
      </div>
      <div className="vv-tf__tool-group">
        <button type="button" className="vv-tf__button" onClick={props.onAddPoint} disabled={disabled}>
          Add point
        </button>
        <button type="button" className="vv-tf__button" onClick={props.onAddStop} disabled={disabled}>
          Add color stop
        </button>
        <button
          type="button"
          className="vv-tf__button"
          onClick={props.onDelete}
          disabled={disabled || props.deleteLabel === null}
          aria-keyshortcuts="Delete Backspace"
        >
          {props.deleteLabel ?? "Delete point"}
        </button>
      </div>
      <div className="vv-tf__tool-group">
        <label className="vv-tf__check">
          <input
            type="checkbox"
            checked={props.scale === "log"}
            disabled={disabled || !props.hasHistogram}
            onChange={(e) => props.onScaleChange(e.target.checked ? "log" : "linear")}
          />
          Log scale
        </label>
      </div>
      <div className="vv-tf__tool-group">
        <label className="vv-tf__select-label">
          Color map
          <select
            className="vv-tf__select"
            value=""
            disabled={disabled}
            onChange={(e) => {
              if (e.target.value) props.onColorMap(e.target.value);
            }}
          >
            <option value="">Choose…</option>
            {COLOR_MAPS.map((map) => (
              <option key={map.id} value={map.id}>
                {map.name}
              </option>
            ))}
            <option value={REVERSE_COLORS}>Reverse current colors</option>
          </select>
        </label>
      </div>
    </div>
  );
}
