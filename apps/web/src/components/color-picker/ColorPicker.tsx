// The color picker of the study component (paper section 4.2 and Figure 1 (a)-2): a hue strip
// and a saturation/brightness area driven by d3-drag, a hex field and a palette of swatches. Controlled: it shows
// `color` and reports each change with an Edit for the host's undo history. The host decides what the color
// applies to (for the transfer function editor: applyColorToSelection).
import type { HexColor } from "@volumevisual/quiz-schema";
import { useId, useState } from "react";
import { type Hsv, hsvToHex, rgbToHsv, syncHsv } from "../../lib/color/hsv.ts";
import { hexToRgb } from "../../lib/color/rgb.ts";
import { LiveRegion, useAnnouncer } from "../../lib/dom/live-region.tsx";
import type { Edit } from "../../lib/history/edit.ts";
import { HexField } from "./HexField.tsx";
import { HueStrip } from "./HueStrip.tsx";
import { rememberColor } from "./model/palette.ts";
import { SaturationValueArea } from "./SaturationValueArea.tsx";
import { SwatchPalette } from "./SwatchPalette.tsx";
import type { ColorPickerProps } from "./types.ts";
import "./color-picker.css";

const IDLE: Hsv = { h: 210, s: 0, v: 0.5 };

interface PickerState {
  /** The `color` prop this state has taken in. */
  seen: HexColor | null;
  hsv: Hsv;
  /** Colors this picker emitted during the current drag: their echoes must not reset the HSV (they may lag). */
  echoes: readonly HexColor[];
  /** Whether the area or strip changed the color since the last gesture ended (then it goes into Recent). */
  touched: boolean;
  recent: readonly HexColor[];
}

export function ColorPicker(props: ColorPickerProps) {
  const { color, onChange, label, disabled = false, targetKey = "" } = props;
  const inactive = disabled || color === null;
  const headingId = useId();
  const areaLabelId = useId();
  const hueLabelId = useId();
  const { message, announce } = useAnnouncer();
  const [state, setState] = useState<PickerState>(() => ({
    seen: color,
    hsv: color ? rgbToHsv(hexToRgb(color)) : IDLE,
    echoes: [],
    touched: false,
    recent: [],
  }));

  // Taking in a new color prop during render (React's "adjusting state when a prop changes").
  let current = state;
  if (color !== state.seen) {
    const echo = color !== null && state.echoes.includes(color);
    current = { ...state, seen: color, hsv: color === null || echo ? state.hsv : syncHsv(state.hsv, color) };
    setState(current);
  }
  const { hsv } = current;
  const shown = color ?? hsvToHex(hsv);

  const input = (next: Hsv, edit: Edit, gesture: boolean) => {
    if (inactive) return;
    const hex = hsvToHex(next);
    setState((s) => ({ ...s, hsv: next, touched: true, echoes: gesture ? [...s.echoes.slice(-7), hex] : s.echoes }));
    // Always sent, even when equal to `color`: during a drag that prop may lag behind what was last sent.
    onChange(hex, edit);
  };
  const endGesture = () =>
    setState((s) =>
      s.touched || s.echoes.length > 0
        ? { ...s, echoes: [], touched: false, recent: rememberColor(s.recent, hsvToHex(s.hsv)) }
        : s,
    );
  const apply = (hex: HexColor, what: string) => {
    if (inactive) return;
    setState((s) => ({ ...s, hsv: syncHsv(s.hsv, hex), recent: rememberColor(s.recent, hex) }));
    if (hex !== color) onChange(hex, { label: "Change color" });
    announce(what ? `${what} ${hex} applied` : `Color ${hex} applied`);
  };
  const keyPrefix = `picker-${targetKey}`;

  return (
    <section className="vv-cp" aria-labelledby={headingId} aria-disabled={inactive || undefined}>
      <h2 id={headingId} className="vv-cp__title">
        {label}
      </h2>
      {color === null && (
        <p className="vv-cp__hint">
          {props.emptyHint ?? "Select a point of the transfer function to choose its color."}
        </p>
      )}
      <div className="vv-cp__body">
        <span id={areaLabelId} className="vv-cp__caption">
          Saturation and brightness
        </span>
        <SaturationValueArea
          hsv={hsv}
          disabled={inactive}
          labelledBy={areaLabelId}
          keyPrefix={keyPrefix}
          onInput={input}
          onGestureEnd={endGesture}
        />
        <div className="vv-cp__row">
          <span id={hueLabelId} className="vv-cp__caption">
            Hue
          </span>
          <HueStrip
            hsv={hsv}
            disabled={inactive}
            labelledBy={hueLabelId}
            keyPrefix={keyPrefix}
            onInput={input}
            onGestureEnd={endGesture}
          />
        </div>
        <div className="vv-cp__row">
          <span className="vv-cp__preview" style={{ background: shown }} aria-hidden="true" />
          <HexField key={shown} color={shown} disabled={inactive} onCommit={(hex) => apply(hex, "")} />
        </div>
        <SwatchPalette
          current={color}
          recent={current.recent}
          disabled={inactive}
          onPick={(hex, name) => apply(hex, name)}
        />
      </div>
      <LiveRegion message={message} />
    </section>
  );
}
