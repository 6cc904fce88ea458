// cutting-box: enclose or exclude a feature's box. The author drags the cutting planes in the study workspace's 3D
// view around the feature and takes them as the box; sliders adjust it per axis. For "enclose", maxKeptFraction
// keeps "not cutting at all" from passing; it can be taken from the reference's cut with a margin.
import { NumberEntry, Pickers, SelectEntry } from "../fields.tsx";
import { boxFromCutting, keptFraction, roundTo, suggestedMaxKept } from "../pickers.ts";
import { type CriterionFormProps, withOptional } from "./form-props.ts";

const AXES = ["x", "y", "z"] as const;
const percent = (f: number) => `${roundTo(f * 100, 1)}%`;

function AxisSliders(props: {
  axis: "x" | "y" | "z";
  span: [number, number];
  onChange: (s: [number, number]) => void;
}) {
  const [lo, hi] = props.span;
  const name = props.axis.toUpperCase();
  return (
    <fieldset className="vv-rubric-editor__axis">
      <legend>
        {name}: {lo.toFixed(2)} to {hi.toFixed(2)}
      </legend>
      <label className="vv-rubric-editor__slider">
        <span>From</span>
        <input
          type="range"
          min={0}
          max={1}
          step={0.01}
          value={lo}
          aria-label={`Box ${name} from`}
          onChange={(e) => props.onChange([Math.min(Number(e.target.value), hi), hi])}
        />
      </label>
      <label className="vv-rubric-editor__slider">
        <span>To</span>
        <input
          type="range"
          min={0}
          max={1}
          step={0.01}
          value={hi}
          aria-label={`Box ${name} to`}
          onChange={(e) => props.onChange([lo, Math.max(Number(e.target.value), lo)])}
        />
      </label>
    </fieldset>
  );
}

export function CuttingBoxForm({ criterion: c, onChange, reference, current }: CriterionFormProps<"cutting-box">) {
  const box = c.box;
  const setAxis = (axis: "x" | "y" | "z", span: [number, number]) => onChange({ ...c, box: { ...box, [axis]: span } });
  return (
    <>
      <SelectEntry
        label="Mode"
        value={c.mode}
        options={[
          { value: "enclose", label: "Enclose: the kept part contains the box" },
          { value: "exclude", label: "Exclude: the kept part does not overlap the box" },
        ]}
        onChange={(mode) => onChange({ ...c, mode })}
      />
      <div className="vv-rubric-editor__box" role="group" aria-label="The feature's box, per axis (0 to 1)">
        {AXES.map((a) => (
          <AxisSliders key={a} axis={a} span={box[a]} onChange={(s) => setAxis(a, s)} />
        ))}
      </div>
      <Pickers>
        {current ? (
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => onChange({ ...c, box: boxFromCutting(current.cutting) })}
          >
            Take the workspace&apos;s cutting box
          </button>
        ) : (
          <span className="vv-rubric-editor__hint">
            Open the workspace and drag the cutting planes around the feature to take them as the box.
          </span>
        )}
        {reference && (
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => onChange({ ...c, box: boxFromCutting(reference.cutting) })}
          >
            Take the reference&apos;s cutting box
          </button>
        )}
      </Pickers>
      {c.mode === "enclose" && (
        <>
          <NumberEntry
            label="Keep at most this fraction of the volume"
            value={c.maxKeptFraction}
            min={0}
            aboveMin
            max={1}
            optional
            onChange={(v) => onChange(withOptional(c, "maxKeptFraction", v))}
          />
          {reference && (
            <Pickers>
              <span className="vv-rubric-editor__hint">
                The reference keeps {percent(keptFraction(reference.cutting))} of the volume.
              </span>
              <button
                type="button"
                className="vv-button vv-button--small"
                onClick={() => onChange({ ...c, maxKeptFraction: suggestedMaxKept(reference.cutting) })}
              >
                Allow the reference&apos;s part plus 10 points ({suggestedMaxKept(reference.cutting)})
              </button>
            </Pickers>
          )}
        </>
      )}
    </>
  );
}
