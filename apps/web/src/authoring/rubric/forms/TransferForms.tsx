// tf-color and tf-opacity: the transfer function at a value (or over a range of values). The target color can be
// taken from the reference's transfer function at the criterion's value, computed with the renderer's own
// evaluateTransfer, so the reference earns the criterion by construction.
import { parseHexInput } from "../../../lib/color/rgb.ts";
import { NumberEntry, Pickers, SelectEntry, TextEntry } from "../fields.tsx";
import { opacityStatistic, roundTo, tfColorAt } from "../pickers.ts";
import { type CriterionFormProps, withOptional } from "./form-props.ts";

export function TfColorForm({ criterion: c, onChange, reference, current }: CriterionFormProps<"tf-color">) {
  const fromReference = reference ? tfColorAt(reference.transferFunction, c.value) : null;
  const fromWorkspace = current ? tfColorAt(current.transferFunction, c.value) : null;
  return (
    <>
      <NumberEntry
        label="Value (0 to 1)"
        value={c.value}
        min={0}
        max={1}
        onChange={(v) => onChange({ ...c, value: v ?? 0 })}
      />
      <div className="vv-rubric-editor__row">
        <TextEntry
          label="Target color"
          value={c.target}
          maxLength={7}
          parse={(text) => {
            const hex = parseHexInput(text);
            return hex
              ? { value: hex, text: hex }
              : { error: `"${text.trim()}" is not a color; enter one like #ff8c1a.` };
          }}
          onChange={(target) => onChange({ ...c, target })}
        />
        <span className="vv-rubric-editor__swatch" style={{ background: c.target }} aria-hidden="true" />
      </div>
      <Pickers>
        {fromReference && (
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => onChange({ ...c, target: fromReference })}
          >
            <span className="vv-rubric-editor__swatch" style={{ background: fromReference }} aria-hidden="true" />
            Take the reference&apos;s color at {c.value} ({fromReference})
          </button>
        )}
        {fromWorkspace && (
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => onChange({ ...c, target: fromWorkspace })}
          >
            <span className="vv-rubric-editor__swatch" style={{ background: fromWorkspace }} aria-hidden="true" />
            Take the workspace&apos;s color at {c.value} ({fromWorkspace})
          </button>
        )}
      </Pickers>
      <div className="vv-rubric-editor__row">
        <NumberEntry
          label="Full points up to ΔE"
          value={c.fullCreditDeltaE ?? 10}
          min={0}
          aboveMin
          max={100}
          onChange={(v) => onChange({ ...c, fullCreditDeltaE: v ?? 10 })}
        />
        <NumberEntry
          label="No points from ΔE"
          value={c.zeroCreditDeltaE}
          min={0}
          aboveMin
          max={150}
          optional
          onChange={(v) => onChange(withOptional(c, "zeroCreditDeltaE", v))}
        />
      </div>
    </>
  );
}

const STATISTICS = [
  { value: "max", label: "Highest opacity (is the feature shown?)" },
  { value: "min", label: "Lowest opacity" },
  { value: "mean", label: "Average opacity" },
] as const;

export function TfOpacityForm({ criterion: c, onChange, reference }: CriterionFormProps<"tf-opacity">) {
  const statistic = c.statistic ?? "max";
  const measured =
    reference && c.from <= c.to ? opacityStatistic(reference.transferFunction, c.from, c.to, statistic) : null;
  return (
    <>
      <div className="vv-rubric-editor__row">
        <NumberEntry
          label="From value"
          value={c.from}
          min={0}
          max={1}
          onChange={(v) => onChange({ ...c, from: v ?? 0 })}
        />
        <NumberEntry label="To value" value={c.to} min={0} max={1} onChange={(v) => onChange({ ...c, to: v ?? 1 })} />
      </div>
      <SelectEntry
        label="Statistic"
        value={statistic}
        options={STATISTICS}
        onChange={(s) => onChange({ ...c, statistic: s })}
      />
      <div className="vv-rubric-editor__row">
        <NumberEntry
          label="Min"
          value={c.min}
          min={0}
          max={1}
          optional
          onChange={(v) => onChange(withOptional(c, "min", v))}
        />
        <NumberEntry
          label="Max"
          value={c.max}
          min={0}
          max={1}
          optional
          onChange={(v) => onChange(withOptional(c, "max", v))}
        />
      </div>
      {measured !== null && (
        <p className="vv-rubric-editor__hint">
          The reference&apos;s {STATISTICS.find((s) => s.value === statistic)!.label.toLowerCase()} here is{" "}
          {roundTo(measured)}.
        </p>
      )}
    </>
  );
}
