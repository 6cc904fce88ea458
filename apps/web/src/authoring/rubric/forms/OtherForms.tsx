// image-ssim, lighting-on and manual: criteria with a few settings and nothing to take from a view.
import { useId } from "react";
import { NumberEntry, SelectEntry } from "../fields.tsx";
import { type CriterionFormProps, withOptional } from "./form-props.ts";

export function ImageSsimForm({ criterion: c, onChange }: CriterionFormProps<"image-ssim">) {
  return (
    <>
      <SelectEntry
        label="Rendered as"
        value={c.mode ?? "dvr"}
        options={[
          { value: "dvr", label: "Direct volume rendering" },
          { value: "ir", label: "Isosurface rendering" },
        ]}
        onChange={(mode) => onChange({ ...c, mode })}
      />
      <div className="vv-rubric-editor__row">
        <NumberEntry
          label="Full points from similarity"
          value={c.fullCreditAt ?? 0.9}
          min={-1}
          max={1}
          onChange={(v) => onChange({ ...c, fullCreditAt: v ?? 0.9 })}
        />
        <NumberEntry
          label="No points at similarity"
          value={c.zeroCreditAt ?? 0.5}
          min={-1}
          max={1}
          onChange={(v) => onChange({ ...c, zeroCreditAt: v ?? 0.5 })}
        />
      </div>
    </>
  );
}

export function LightingOnForm({ criterion: c, onChange }: CriterionFormProps<"lighting-on">) {
  return (
    <NumberEntry
      label="At least this diffuse light (0 to 1)"
      value={c.minDiffuse}
      min={0}
      max={1}
      optional
      onChange={(v) => onChange(withOptional(c, "minDiffuse", v))}
    />
  );
}

export function ManualForm({ criterion: c, onChange }: CriterionFormProps<"manual">) {
  const id = useId();
  return (
    <div className="vv-rubric-editor__field">
      <label htmlFor={id} className="vv-rubric-editor__field-label">
        Guidance for the person who grades
      </label>
      <textarea
        id={id}
        className="vv-rubric-editor__input"
        rows={3}
        maxLength={2000}
        value={c.guidance}
        onChange={(e) => onChange({ ...c, guidance: e.target.value })}
      />
    </div>
  );
}
