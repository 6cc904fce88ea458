// Isosurface Rendering (paper section 4.1, "using a slider, users can go through each of the representative
// isosurfaces"): the Isovalue slider steps through the representatives chosen by the isosurface similarity map,
// showing each value in data units, and the map itself as a small picture with the representatives marked on its
// diagonal (click one to show it). While the server still prepares them, their progress shows instead.
import { isLocalId } from "../local/local-process.ts";
import { useStudy } from "../store/context.tsx";
import { stageLabel } from "../store/load-state.ts";
import { formatDataValue, formatPercent } from "../state/format.ts";
import { nearestIndex } from "../state/params-edits.ts";
import { linearScale } from "../state/slider-scale.ts";
import { Slider } from "./primitives.tsx";

export function IsosurfaceGroup({ disabled }: { disabled?: boolean }) {
  const isovalue = useStudy((s) => s.params?.isovalue);
  const variable = useStudy((s) => s.variable);
  const similarity = useStudy((s) => s.similarity);
  const derived = useStudy((s) => s.load.derived);
  const mesh = useStudy((s) => s.load.mesh);
  const setIsovalue = useStudy((s) => s.setIsovalue);
  const note = useStudy((s) => s.noteControl);
  const where = useStudy((s) => (isLocalId(s.dataset?.id) ? "in this browser" : "on the server"));
  if (isovalue === undefined || !variable) return null;

  const reps = variable.build.state === "built" ? variable.build.representatives.map((r) => r.isovalue) : [];
  const range = variable.range;
  const unit = variable.unit;
  const show = (v: number) => formatDataValue(v, range, unit);
  const index = reps.length ? nearestIndex(reps, isovalue) : 0;
  const custom = reps.length > 0 && reps[index] !== isovalue;

  return (
    <div className="vv-group">
      {reps.length > 0 ? (
        <Slider
          label="Isovalue"
          value={index}
          scale={linearScale(0, reps.length - 1, 1)}
          format={() => show(isovalue)}
          valueText={(i) =>
            custom && i === index
              ? `${show(isovalue)}, between representatives`
              : `${show(reps[i] ?? isovalue)}, representative ${i + 1} of ${reps.length}`
          }
          ticks={reps.map((_, i) => i)}
          disabled={disabled}
          onFocus={() => note("isovalue")}
          onChange={(i) => {
            const v = reps[i];
            if (v !== undefined) setIsovalue(v);
          }}
          hint={
            <>
              {reps.length} representative isovalues from {formatDataValue(range[0], range, unit)} to{" "}
              {formatDataValue(range[1], range, unit)}.
              {mesh.status === "loading" && mesh.isovalue === isovalue && (
                <span className="vv-inline-status" role="status">
                  {" "}
                  {mesh.source === "worker" ? "Extracting the surface (marching cubes)…" : "Loading the surface…"}
                </span>
              )}
            </>
          }
        />
      ) : (
        <div className="vv-slider" data-disabled>
          <div className="vv-slider__head">
            <span className="vv-slider__label">Isovalue</span>
            <span className="vv-slider__value">{show(isovalue)}</span>
          </div>
          <p className="vv-slider__hint" role="status">
            {derived.status === "error"
              ? `The representative isovalues could not be prepared: ${derived.message ?? "unknown error"}`
              : `Finding the representative isosurfaces ${where}: ${stageLabel(derived.stage)}${
                  derived.fraction ? `, ${formatPercent(derived.fraction)}` : ""
                }…`}
          </p>
        </div>
      )}
      {similarity && reps.length > 0 && (
        <SimilarityMap
          src={variable.urls.similarityImage}
          count={similarity.isovalues.length}
          indices={similarity.representativeIndices}
          values={reps}
          current={custom ? -1 : index}
          format={show}
          disabled={disabled ?? false}
          onPick={(i) => {
            note("isovalue");
            const v = reps[i];
            if (v !== undefined) setIsovalue(v);
          }}
        />
      )}
    </div>
  );
}

interface SimilarityMapProps {
  src: string;
  /** Isovalues sampled for the map (its rows and columns). */
  count: number;
  /** Each representative's row in the map, in the order of `values`. */
  indices: readonly number[];
  values: readonly number[];
  current: number;
  format: (v: number) => string;
  disabled: boolean;
  onPick: (index: number) => void;
}

function SimilarityMap(props: SimilarityMapProps) {
  const { count, indices, values } = props;
  return (
    <figure className="vv-simmap">
      <div className="vv-simmap__frame">
        <img
          src={props.src}
          width={148}
          height={148}
          alt={`Isosurface similarity map of ${count} sampled isovalues, lowest at the top left; bright means similar surfaces.`}
        />
        {indices.map((row, i) => {
          const at = ((row + 0.5) / count) * 100;
          const value = values[i];
          if (value === undefined) return null;
          return (
            <button
              key={row}
              type="button"
              className="vv-simmap__marker"
              data-current={props.current === i || undefined}
              style={{ left: `${at}%`, top: `${at}%` }}
              disabled={props.disabled}
              aria-label={`Show isovalue ${props.format(value)}`}
              aria-pressed={props.current === i}
              title={`Isovalue ${props.format(value)}`}
              onClick={() => props.onPick(i)}
            />
          );
        })}
      </div>
      <figcaption>
        Isosurface similarity map: each cell compares the surfaces of two isovalues (bright = alike). The marked
        diagonal points are the representatives; bright blocks are ranges of isovalues that show the same structure.
      </figcaption>
    </figure>
  );
}
