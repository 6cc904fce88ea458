// The control panel's building blocks: every control's accessible name is exactly its visible
// label ("X min"), each is a native input (keyboard operable as browsers make them), and each shows its value,
// with units where it has them. Focusing or changing a control tells the pipeline strip which step it is.
import { type ReactNode, useId } from "react";
import type { SliderScale } from "../state/slider-scale.ts";

export interface SliderProps {
  /** The visible label and the accessible name. */
  label: string;
  value: number;
  scale: SliderScale;
  onChange: (value: number) => void;
  /** The value as shown beside the slider ("0.30", "25%", "58.8 HU"). */
  format: (value: number) => string;
  /** What a screen reader says for the value; `format` when absent. */
  valueText?: (value: number) => string;
  disabled?: boolean | undefined;
  onFocus?: (() => void) | undefined;
  /** A short line under the slider (the unit, what the value means). */
  hint?: ReactNode | undefined;
  /** Tick marks at these positions (the representative isovalues). */
  ticks?: readonly number[];
  testId?: string;
}

export function Slider(props: SliderProps) {
  const id = useId();
  const { scale, value } = props;
  const shown = props.format(value);
  const listId = props.ticks ? `${id}-ticks` : undefined;
  const position = scale.toPosition(value);
  const fill = ((position - scale.min) / (scale.max - scale.min || 1)) * 100;
  return (
    <div className="vv-slider" data-disabled={props.disabled || undefined}>
      <div className="vv-slider__head">
        <label htmlFor={id} className="vv-slider__label">
          {props.label}
        </label>
        <output htmlFor={id} className="vv-slider__value" aria-hidden="true">
          {shown}
        </output>
      </div>
      <input
        id={id}
        type="range"
        className="vv-range"
        style={{ ["--fill" as string]: `${fill}%` }}
        min={scale.min}
        max={scale.max}
        step={scale.step}
        value={position}
        list={listId}
        disabled={props.disabled}
        aria-valuetext={props.valueText ? props.valueText(value) : shown}
        data-testid={props.testId}
        onFocus={props.onFocus}
        onChange={(e) => {
          const next = scale.toValue(Number(e.currentTarget.value));
          if (next !== value) props.onChange(next);
        }}
      />
      {props.ticks && (
        <datalist id={listId}>
          {props.ticks.map((t) => (
            <option key={t} value={t} />
          ))}
        </datalist>
      )}
      {props.hint && <p className="vv-slider__hint">{props.hint}</p>}
    </div>
  );
}

export interface SwitchProps {
  label: string;
  checked: boolean;
  onChange: (checked: boolean) => void;
  disabled?: boolean | undefined;
  onFocus?: (() => void) | undefined;
  hint?: ReactNode | undefined;
}

export function Switch(props: SwitchProps) {
  const id = useId();
  return (
    <div className="vv-switch-row">
      <label className="vv-switch" htmlFor={id}>
        <input
          id={id}
          type="checkbox"
          role="switch"
          checked={props.checked}
          disabled={props.disabled}
          onFocus={props.onFocus}
          onChange={(e) => props.onChange(e.currentTarget.checked)}
        />
        <span className="vv-switch__track" aria-hidden="true" />
        <span className="vv-switch__label">{props.label}</span>
        <span className="vv-switch__state" aria-hidden="true">
          {props.checked ? "On" : "Off"}
        </span>
      </label>
      {props.hint && <p className="vv-slider__hint">{props.hint}</p>}
    </div>
  );
}

export interface SegmentedProps<T extends string> {
  /** The group's visible legend and accessible name. */
  legend: string;
  /** Hide the legend visually (it is still the group's name). */
  hideLegend?: boolean;
  options: readonly { value: T; label: string; title?: string }[];
  value: T;
  onChange: (value: T) => void;
  disabled?: boolean | undefined;
  onFocus?: (() => void) | undefined;
  className?: string;
}

export function Segmented<T extends string>(props: SegmentedProps<T>) {
  const name = useId();
  return (
    <fieldset className={`vv-segmented ${props.className ?? ""}`} disabled={props.disabled}>
      <legend className={props.hideLegend ? "vv-visually-hidden" : "vv-segmented__legend"}>{props.legend}</legend>
      <div className="vv-segmented__options">
        {props.options.map((o) => (
          <label key={o.value} className="vv-segmented__option" title={o.title}>
            <input
              type="radio"
              name={name}
              value={o.value}
              checked={props.value === o.value}
              onFocus={props.onFocus}
              onChange={() => props.onChange(o.value)}
            />
            <span>{o.label}</span>
          </label>
        ))}
      </div>
    </fieldset>
  );
}

export interface FoldGroupProps {
  title: string;
  open: boolean;
  onToggle: (open: boolean) => void;
  /** Marks the group whose values differ from the data set's defaults. */
  changed?: boolean;
  children: ReactNode;
  tourId?: string;
  disabled?: boolean | undefined;
}

export function FoldGroup(props: FoldGroupProps) {
  const id = useId();
  return (
    <section className="vv-fold" data-tour={props.tourId} data-open={props.open}>
      <h2 className="vv-fold__heading">
        <button
          type="button"
          className="vv-fold__toggle"
          aria-expanded={props.open}
          aria-controls={id}
          aria-describedby={props.changed ? `${id}-changed` : undefined}
          onClick={() => props.onToggle(!props.open)}
        >
          <svg className="vv-fold__chevron" width="10" height="10" viewBox="0 0 10 10" aria-hidden="true">
            <path d="M3 1.5 6.5 5 3 8.5" fill="none" stroke="currentColor" strokeWidth="1.6" />
          </svg>
          {props.title}
          {props.changed && <span className="vv-fold__changed" aria-hidden="true" title="Changed from the defaults" />}
        </button>
      </h2>
      {props.changed && (
        <span id={`${id}-changed`} hidden>
          changed from the defaults
        </span>
      )}
      <div id={id} className="vv-fold__body" hidden={!props.open} aria-disabled={props.disabled || undefined}>
        {props.children}
      </div>
    </section>
  );
}
