// parameter-range and view-range: a value with optional bounds, taken from the reference or the workspace as
// "value ± tolerance".
import {
  parameterValue,
  RubricParameterSchema,
  type RenderParams,
  type RubricParameter,
} from "@volumevisual/quiz-schema";
import { useState } from "react";
import { NumberEntry, Pickers, SelectEntry } from "../fields.tsx";
import { rangeAround, roundTo, viewMeasure } from "../pickers.ts";
import { type CriterionFormProps, withOptional } from "./form-props.ts";

const PARAMETER_NAMES: Record<RubricParameter, string> = {
  samplingRate: "Sampling rate",
  isovalue: "Isovalue",
  "lighting.ambient": "Ambient light",
  "lighting.diffuse": "Diffuse light",
  "lighting.specular": "Specular light",
  "lighting.shininess": "Shininess",
  "lighting.contrast": "Lighting contrast",
  "view.translateX": "Horizontal shift of the view",
  "view.translateY": "Vertical shift of the view",
  "cutting.x.min": "Lower X cutting plane",
  "cutting.x.max": "Upper X cutting plane",
  "cutting.x.width": "Part kept along X",
  "cutting.y.min": "Lower Y cutting plane",
  "cutting.y.max": "Upper Y cutting plane",
  "cutting.y.width": "Part kept along Y",
  "cutting.z.min": "Lower Z cutting plane",
  "cutting.z.max": "Upper Z cutting plane",
  "cutting.z.width": "Part kept along Z",
};
const PARAMETER_OPTIONS = RubricParameterSchema.options.map((p) => ({ value: p, label: PARAMETER_NAMES[p] }));

interface Source {
  name: string;
  params: RenderParams | null;
}

/** Buttons that set [min, max] to a source's value ± the tolerance typed beside them. */
function TakeRange(props: {
  sources: readonly Source[];
  valueOf: (p: RenderParams) => number;
  floor?: number;
  onTake: (range: { min: number; max: number }) => void;
}) {
  const [tolerance, setTolerance] = useState<number>(0.1);
  const available = props.sources.filter((s): s is { name: string; params: RenderParams } => s.params !== null);
  if (available.length === 0) return null;
  return (
    <Pickers>
      <NumberEntry label="Tolerance (±)" value={tolerance} min={0} onChange={(t) => setTolerance(t ?? 0)} />
      {available.map((s) => {
        const v = props.valueOf(s.params);
        return (
          <button
            key={s.name}
            type="button"
            className="vv-button vv-button--small"
            onClick={() => props.onTake(rangeAround(v, tolerance, props.floor))}
          >
            Take from the {s.name} ({roundTo(v)} ± {tolerance})
          </button>
        );
      })}
    </Pickers>
  );
}

function Bounds<C extends { min?: number | undefined; max?: number | undefined }>(props: {
  criterion: C;
  onChange: (c: C) => void;
  above?: number;
}) {
  const { criterion: c } = props;
  const bound = props.above === undefined ? {} : { min: props.above, aboveMin: true };
  return (
    <div className="vv-rubric-editor__row">
      <NumberEntry
        label="Min"
        value={c.min}
        optional
        {...bound}
        onChange={(v) => props.onChange(withOptional(c, "min", v))}
      />
      <NumberEntry
        label="Max"
        value={c.max}
        optional
        {...bound}
        onChange={(v) => props.onChange(withOptional(c, "max", v))}
      />
    </div>
  );
}

export function ParameterRangeForm({
  criterion: c,
  onChange,
  reference,
  current,
}: CriterionFormProps<"parameter-range">) {
  return (
    <>
      <SelectEntry
        label="Parameter"
        value={c.parameter}
        options={PARAMETER_OPTIONS}
        onChange={(parameter) => onChange({ ...c, parameter })}
      />
      <Bounds criterion={c} onChange={onChange} />
      <TakeRange
        sources={[
          { name: "reference", params: reference },
          { name: "workspace", params: current },
        ]}
        valueOf={(p) => parameterValue(p, c.parameter)}
        onTake={(range) => onChange({ ...c, ...range })}
      />
    </>
  );
}

export function ViewRangeForm({ criterion: c, onChange, reference, current }: CriterionFormProps<"view-range">) {
  return (
    <>
      <SelectEntry
        label="Measure"
        value={c.measure}
        options={[
          { value: "scale", label: "Scale (1 fits the volume)" },
          { value: "distance", label: "Camera distance (radii of the volume)" },
        ]}
        onChange={(measure) => onChange({ ...c, measure })}
      />
      <Bounds criterion={c} onChange={onChange} above={0} />
      <TakeRange
        sources={[
          { name: "workspace", params: current },
          { name: "reference", params: reference },
        ]}
        valueOf={(p) => viewMeasure(p.view, c.measure)}
        floor={0.01}
        onTake={(range) => onChange({ ...c, ...range })}
      />
    </>
  );
}
