// The control panel's foldable groups (paper section 4.2, Figure 1 (a)-(c)): Cutting Plane, Lighting Parameters,
// Viewing Parameters and Volume Rendering. Each reads and writes the store; none keeps state of its own.
import { DEFAULT_VIEW } from "@volumevisual/quiz-schema";
import { useStudy } from "../store/context.tsx";
import { formatFixed, formatPercent } from "../state/format.ts";
import { type Axis, LIMITS } from "../state/params-edits.ts";
import { linearScale, logScale } from "../state/slider-scale.ts";
import { VIEW_SCALE } from "./view-scale.ts";
import { Segmented, Slider, Switch } from "./primitives.tsx";

const UNIT = linearScale(0, 1, 0.01);
const TRANSLATE = linearScale(LIMITS.translate[0], LIMITS.translate[1], 0.01);
const SHININESS = logScale(LIMITS.shininess[0], LIMITS.shininess[1], 160, 3);
const SAMPLING = logScale(LIMITS.samplingRate[0], LIMITS.samplingRate[1], 220, 2);
const AXES: Axis[] = ["x", "y", "z"];

export interface GroupProps {
  disabled?: boolean | undefined;
}

export function CuttingGroup({ disabled }: GroupProps) {
  const cutting = useStudy((s) => s.params?.cutting);
  const dims = useStudy((s) => s.dataset?.dims);
  const setCutting = useStudy((s) => s.setCutting);
  const note = useStudy((s) => s.noteControl);
  if (!cutting) return null;
  return (
    <div className="vv-group">
      {AXES.map((axis, a) => {
        const n = dims?.[a] ?? 0;
        const text = (v: number) =>
          n > 1 ? `${formatPercent(v)}, slice ${Math.round(v * (n - 1))} of ${n - 1}` : formatPercent(v);
        return (
          <div key={axis} className="vv-pair">
            {(["min", "max"] as const).map((end) => (
              <Slider
                key={end}
                label={`${axis.toUpperCase()} ${end}`}
                value={cutting[axis][end === "min" ? 0 : 1]}
                scale={UNIT}
                format={formatPercent}
                valueText={text}
                disabled={disabled}
                onFocus={() => note("cutting")}
                onChange={(v) => setCutting(axis, end, v)}
              />
            ))}
          </div>
        );
      })}
      <p className="vv-group__hint">
        The part of the volume that is kept, in percent of its extent along each axis; both panels are cut the same.
      </p>
    </div>
  );
}

export function LightingGroup({ disabled }: GroupProps) {
  const lighting = useStudy((s) => s.params?.lighting);
  const setLighting = useStudy((s) => s.setLighting);
  const note = useStudy((s) => s.noteControl);
  if (!lighting) return null;
  const focus = () => note("lighting");
  const two = (v: number) => formatFixed(v, 2);
  return (
    <div className="vv-group">
      <Switch
        label="Lighting"
        checked={lighting.enabled}
        disabled={disabled}
        onFocus={() => note("lighting-enabled")}
        onChange={(enabled) => setLighting({ enabled })}
        hint="Shades the volume by its gradient (Blinn-Phong, light at the eye). The isosurface is always lit."
      />
      <Slider
        label="Ambient"
        value={lighting.ambient}
        scale={UNIT}
        format={two}
        disabled={disabled}
        onFocus={focus}
        onChange={(ambient) => setLighting({ ambient })}
      />
      <Slider
        label="Diffuse"
        value={lighting.diffuse}
        scale={UNIT}
        format={two}
        disabled={disabled}
        onFocus={focus}
        onChange={(diffuse) => setLighting({ diffuse })}
      />
      <Slider
        label="Specular"
        value={lighting.specular}
        scale={UNIT}
        format={two}
        disabled={disabled}
        onFocus={focus}
        onChange={(specular) => setLighting({ specular })}
      />
      <Slider
        label="Shininess"
        value={lighting.shininess}
        scale={SHININESS}
        format={(v) => formatFixed(v, v < 10 ? 1 : 0)}
        valueText={(v) => `${formatFixed(v, v < 10 ? 1 : 0)} (1 to 256)`}
        disabled={disabled}
        onFocus={focus}
        onChange={(shininess) => setLighting({ shininess })}
      />
      <Slider
        label="Contrast"
        value={lighting.contrast}
        scale={UNIT}
        format={two}
        disabled={disabled}
        onFocus={focus}
        onChange={(contrast) => setLighting({ contrast })}
        hint="Contrast is wrap lighting: light reaches past the silhouette, softening the shading."
      />
    </div>
  );
}

export function ViewingGroup({ disabled }: GroupProps) {
  const view = useStudy((s) => s.params?.view);
  const axes = useStudy((s) => s.params?.axes ?? false);
  const defaults = useStudy((s) => s.defaults?.view);
  const patchView = useStudy((s) => s.patchView);
  const setView = useStudy((s) => s.setView);
  const setAxes = useStudy((s) => s.setAxes);
  const note = useStudy((s) => s.noteControl);
  if (!view) return null;
  const focus = () => note("view");
  const signed = (v: number) => `${v > 0 ? "+" : v < 0 ? "−" : ""}${formatFixed(Math.abs(v), 2)}`;
  return (
    <div className="vv-group">
      <Slider
        label="Translate X"
        value={view.translateX}
        scale={TRANSLATE}
        format={signed}
        valueText={(v) => `${signed(v)} radii (−2 to 2)`}
        disabled={disabled}
        onFocus={focus}
        onChange={(translateX) => patchView({ translateX })}
      />
      <Slider
        label="Translate Y"
        value={view.translateY}
        scale={TRANSLATE}
        format={signed}
        valueText={(v) => `${signed(v)} radii (−2 to 2)`}
        disabled={disabled}
        onFocus={focus}
        onChange={(translateY) => patchView({ translateY })}
      />
      <Slider
        label="Scale"
        value={view.scale}
        scale={VIEW_SCALE}
        format={(v) => `${formatFixed(v, v < 1 ? 2 : 1)}×`}
        valueText={(v) => `${formatFixed(v, 2)} times (0.05 to 20)`}
        disabled={disabled}
        onFocus={focus}
        onChange={(scale) => patchView({ scale })}
        hint="Translate moves the volume in radii of its bounding sphere; Scale 1 fits it to the panel."
      />
      <Segmented
        legend="Projection"
        options={[
          { value: "perspective", label: "Perspective" },
          { value: "orthographic", label: "Orthographic" },
        ]}
        value={view.projection}
        disabled={disabled}
        onFocus={() => note("projection")}
        onChange={(projection) => patchView({ projection })}
      />
      <Switch
        label="Axes"
        checked={axes}
        disabled={disabled}
        onFocus={() => note("axes")}
        onChange={setAxes}
        hint="Red, green and blue lines along the volume's x, y and z axes."
      />
      <p className="vv-group__actions">
        <button
          type="button"
          className="vv-button vv-button--small"
          disabled={disabled}
          onClick={() => setView(defaults ?? { ...DEFAULT_VIEW, rotation: [0, 0, 0, 1] })}
        >
          Reset view
        </button>
      </p>
    </div>
  );
}

export function VolumeRenderingGroup({ disabled }: GroupProps) {
  const rate = useStudy((s) => s.params?.samplingRate);
  const setRate = useStudy((s) => s.setSamplingRate);
  const note = useStudy((s) => s.noteControl);
  if (rate === undefined) return null;
  const voxels = 0.5 / rate;
  return (
    <div className="vv-group">
      <Slider
        label="Sampling Rate"
        value={rate}
        scale={SAMPLING}
        format={(v) => formatFixed(v, v < 1 ? 2 : 1)}
        valueText={(v) => `${formatFixed(v, 2)}: a sample every ${formatFixed(0.5 / v, 2)} voxel (0.1 to 16)`}
        disabled={disabled}
        onFocus={() => note("sampling-rate")}
        onChange={setRate}
        hint={`A sample every ${formatFixed(voxels, voxels < 0.1 ? 3 : 2)} voxel along each ray. Opacity is corrected for the rate, so brightness stays; only detail and cost change.`}
      />
    </div>
  );
}
