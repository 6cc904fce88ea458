// The pipeline strip under each panel (state/pipeline.ts): the technique's steps, the one the control being
// changed belongs to highlighted, and one line on what that step does with it.
import { Fragment } from "react";
import { useStudy } from "../store/context.tsx";
import { PIPELINE_STEPS, pipelineFocus, type Technique } from "../state/pipeline.ts";

const NAMES: Record<Technique, string> = { dvr: "Direct volume rendering pipeline", ir: "Isosurface pipeline" };

export function PipelineStrip({ technique }: { technique: Technique }) {
  const control = useStudy((s) => s.lastControl);
  const viewMode = useStudy((s) => s.viewMode);
  const focus = control ? pipelineFocus(control, viewMode)[technique] : null;
  const steps = PIPELINE_STEPS[technique];
  return (
    <div className="vv-pipeline" role="group" aria-label={NAMES[technique]} data-technique={technique}>
      <ol className="vv-pipeline__steps">
        {steps.map((step, i) => (
          <Fragment key={step.id}>
            <li
              className="vv-pipeline__step"
              data-step={step.id}
              data-active={focus?.step === step.id || undefined}
              aria-current={focus?.step === step.id ? "step" : undefined}
            >
              {step.label}
            </li>
            {i < steps.length - 1 && (
              <li className="vv-pipeline__arrow" aria-hidden="true">
                →
              </li>
            )}
          </Fragment>
        ))}
      </ol>
      <p className="vv-pipeline__explain" data-testid={`pipeline-${technique}`}>
        {focus
          ? focus.explanation
          : control
            ? "This control does not change this technique's image."
            : "Change a control to see which step of the pipeline it works on."}
      </p>
    </div>
  );
}
