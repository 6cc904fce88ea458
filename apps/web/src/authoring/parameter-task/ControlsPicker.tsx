// Which control groups a student may use, and what the task's panel shows (quiz-schema scene.ts): a checkbox per
// group with the paper's default beside it, and the panel mode.
import type { ControlGroup, PanelMode } from "@volumevisual/quiz-schema";
import { PAPER_CONTROLS, withControls, withPanel, type Task } from "./task-edits.ts";

const GROUPS: { key: ControlGroup; label: string }[] = [
  { key: "transferFunction", label: "Transfer function editor and color picker" },
  { key: "cutting", label: "Cutting planes" },
  { key: "lighting", label: "Lighting" },
  { key: "viewing", label: "Viewing: rotate, translate and scale" },
  { key: "samplingRate", label: "Sampling rate" },
  { key: "isovalue", label: "Isovalue" },
  { key: "axes", label: "Axes" },
];

const PANELS: { value: PanelMode; label: string }[] = [
  { value: "dvr", label: "Direct volume rendering (DVR)" },
  { value: "ir", label: "Isosurface rendering (IR)" },
  { value: "switch", label: "Either, with a DVR/IR switch" },
];

export function ControlsPicker({ question, onChange }: { question: Task; onChange: (next: Task) => void }) {
  const controls = { ...PAPER_CONTROLS, ...question.scene.controls };
  return (
    <div className="vv-pt-row">
      <fieldset className="vv-pt-fieldset">
        <legend>Controls a student may use</legend>
        {GROUPS.map((g) => (
          <label key={g.key} className="vv-pt-choice">
            <input
              type="checkbox"
              checked={controls[g.key]}
              onChange={(e) => onChange(withControls(question, { [g.key]: e.currentTarget.checked }))}
            />
            {g.label}
            <span className="vv-muted"> (paper: {PAPER_CONTROLS[g.key] ? "on" : "off"})</span>
          </label>
        ))}
        <p className="vv-muted vv-pt-hint">
          The server refuses an answer that changes a group that is off away from the starting state.
        </p>
      </fieldset>
      <fieldset className="vv-pt-fieldset">
        <legend>The student&apos;s panel shows</legend>
        {PANELS.map((p) => (
          <label key={p.value} className="vv-pt-choice">
            <input
              type="radio"
              name={`panel-${question.id}`}
              value={p.value}
              checked={question.scene.panel === p.value}
              onChange={() => onChange(withPanel(question, p.value))}
            />
            {p.label}
          </label>
        ))}
      </fieldset>
    </div>
  );
}
