// view-direction: a volume axis points in a screen direction. "The current view direction" reads the workspace's
// view rotation (the author turns the volume in the 3D view until it looks right) and fills in the volume axis
// that points most nearly in the chosen screen direction.
import {
  ScreenDirectionSchema,
  VolumeAxisSchema,
  type ScreenDirection,
  type VolumeAxis,
} from "@volumevisual/quiz-schema";
import { NumberEntry, Pickers, SelectEntry } from "../fields.tsx";
import { axisAngle, axisPointing } from "../pickers.ts";
import type { CriterionFormProps } from "./form-props.ts";

const SCREEN_WORDS: Record<ScreenDirection, string> = {
  up: "up",
  down: "down",
  left: "left",
  right: "right",
  "toward-viewer": "toward the viewer",
  "away-from-viewer": "away from the viewer",
};

export function ViewDirectionForm({
  criterion: c,
  onChange,
  reference,
  current,
}: CriterionFormProps<"view-direction">) {
  const off = (rotation: [number, number, number, number]) => Math.round(axisAngle(rotation, c.volumeAxis, c.screen));
  return (
    <>
      <div className="vv-rubric-editor__row">
        <SelectEntry<VolumeAxis>
          label="Volume axis"
          value={c.volumeAxis}
          options={VolumeAxisSchema.options.map((a) => ({ value: a, label: a }))}
          onChange={(volumeAxis) => onChange({ ...c, volumeAxis })}
        />
        <SelectEntry<ScreenDirection>
          label="Points"
          value={c.screen}
          options={ScreenDirectionSchema.options.map((s) => ({ value: s, label: SCREEN_WORDS[s] }))}
          onChange={(screen) => onChange({ ...c, screen })}
        />
        <NumberEntry
          label="Within degrees"
          value={c.maxAngleDeg ?? 30}
          min={0}
          aboveMin
          max={180}
          onChange={(v) => onChange({ ...c, maxAngleDeg: v ?? 30 })}
        />
      </div>
      <Pickers>
        {current ? (
          <button
            type="button"
            className="vv-button vv-button--small"
            onClick={() => onChange({ ...c, volumeAxis: axisPointing(current.view.rotation, c.screen).volumeAxis })}
          >
            The current view direction: the axis pointing {SCREEN_WORDS[c.screen]} (
            {axisPointing(current.view.rotation, c.screen).volumeAxis})
          </button>
        ) : (
          <span className="vv-rubric-editor__hint">
            Open the workspace and turn the volume as it should be seen to take the current view direction.
          </span>
        )}
        {current && (
          <span className="vv-rubric-editor__hint">
            In the workspace, {c.volumeAxis} is {off(current.view.rotation)}° from pointing {SCREEN_WORDS[c.screen]}.
          </span>
        )}
        {reference && (
          <span className="vv-rubric-editor__hint">
            In the reference, {c.volumeAxis} is {off(reference.view.rotation)}° from pointing {SCREEN_WORDS[c.screen]}.
          </span>
        )}
      </Pickers>
    </>
  );
}
