// The local pipeline's steps, each with its own progress bar, and Cancel. Once the volume is open (`opened`) the
// same list goes on for the similarity map and representatives, and Cancel stops only those.
import type { LocalStep } from "./local-protocol.ts";
import { LOCAL_STEPS } from "./local-protocol.ts";
import type { StepState } from "./local-store.ts";

const STEP_NAMES: Record<LocalStep, string> = {
  read: "Reading the files",
  parse: "Parsing the volume",
  stats: "Histogram and gradients",
  similarity: "Similarity map",
  meshes: "Representative isosurfaces",
  save: "Saving to My volumes",
};

export function LocalProgress({
  label,
  steps,
  opened = false,
  onCancel,
}: {
  label: string;
  steps: Record<LocalStep, StepState>;
  opened?: boolean;
  onCancel: () => void;
}) {
  return (
    <div className="vv-local__progress" role="group" aria-label={`Processing ${label}`}>
      <p className="vv-local__status" role="status">
        {opened
          ? `${label} is open; finding its representative isosurfaces in this browser…`
          : `Processing ${label} in this browser…`}
      </p>
      <ol className="vv-local__steps">
        {LOCAL_STEPS.map((s) => {
          const step = steps[s];
          return (
            <li key={s} className="vv-local__step" data-step={s} data-status={step.status}>
              <span className="vv-local__step-name">
                {STEP_NAMES[s]}
                {step.detail && step.status === "running" ? ` (${step.detail})` : ""}
              </span>
              <progress
                max={1}
                value={step.status === "done" ? 1 : step.fraction}
                aria-label={STEP_NAMES[s]}
                data-fraction={step.status === "done" ? 1 : step.fraction.toFixed(2)}
              />
            </li>
          );
        })}
      </ol>
      <button type="button" className="vv-button vv-button--small" onClick={onCancel}>
        Cancel
      </button>
    </div>
  );
}
