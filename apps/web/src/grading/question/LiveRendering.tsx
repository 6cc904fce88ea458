// The student's answer rendered live by the real renderer (packages/renderer through the study component's stage,
// as the quiz player mounts it: quiz/QuizPage.tsx, quiz/player/SceneWorkspace.tsx): the TA can rotate, pan and zoom
// it, and switch between DVR and IR where the question's panel switches. It starts in the mode the question asks the
// student to work in (quiz-schema taskMode). A page of its own store and stage, so the grading page's other parts
// stay light; the TA's view changes stay on this page and never touch the answer.
import type { PanelMode as QuestionPanel, RenderMode, RenderParams } from "@volumevisual/quiz-schema";
import { useEffect, useState } from "react";
import { httpDatasetDeps } from "../../study/data/dataset-deps.ts";
import { Segmented } from "../../study/controls/primitives.tsx";
import { RenderPanel } from "../../study/layout/RenderPanel.tsx";
import { createStage } from "../../study/layout/stage.ts";
import { StageCanvas, StageProvider } from "../../study/layout/stage-context.tsx";
import { StudyStoreProvider, useStudy } from "../../study/store/context.tsx";
import { isSettled } from "../../study/store/load-state.ts";
import { createStudyStore } from "../../study/store/study-store.ts";
import "../../study/study.css";

const MODES = [
  { value: "dvr", label: "DVR", title: "Direct volume rendering" },
  { value: "ir", label: "IR", title: "Isosurface rendering" },
] as const;

function makeLive() {
  const deps = httpDatasetDeps();
  const store = createStudyStore({ deps, preferences: { showPipeline: false } });
  const stage = createStage(store, (status) => store.getState().setRendererStatus(status));
  return { deps, store, stage };
}

function Panel(props: { panel: QuestionPanel; initialMode: RenderMode }) {
  const [mode, setMode] = useState<RenderMode>(props.initialMode);
  const shown = props.panel === "switch" ? mode : props.panel;
  const status = useStudy((s) =>
    s.load.error ? "error" : isSettled(s.load, s.params?.isovalue ?? null) ? "ready" : "loading",
  );
  const error = useStudy((s) => s.load.error);
  return (
    <div className="vv-grade-live" data-status={status} data-mode={shown}>
      <div className="vv-grade-live__grid vv-workspace__grid">
        <StageCanvas />
        <div className="vv-workspace__left">
          <RenderPanel
            id="grade-live"
            mode={shown}
            title={shown === "ir" ? "Isosurface rendering" : "Direct volume rendering"}
            subtitle="the student's settings, live"
            actions={
              props.panel === "switch" ? (
                <Segmented
                  legend="Rendering shown"
                  hideLegend
                  options={MODES}
                  value={mode}
                  onChange={(m) => setMode(m)}
                  className="vv-quiz-switch"
                />
              ) : null
            }
          />
        </div>
      </div>
      {error && (
        <p className="vv-admin__error" role="alert">
          The live rendering could not be shown: {error} The grader&apos;s images below still show the answer.
        </p>
      )}
    </div>
  );
}

export function LiveRendering(props: { params: RenderParams; panel: QuestionPanel; mode: RenderMode }) {
  const [live] = useState(makeLive);
  const { store, stage, deps } = live;
  const datasetKey = `${props.params.dataset.id}/${props.params.dataset.variable ?? ""}`;

  // A new data set opens with the answer's parameters; on the same one the parameters are replaced in place, so
  // stepping through answers or revisions does not reload the volume.
  useEffect(() => {
    const s = store.getState();
    const same = s.params !== null && `${s.params.dataset.id}/${s.params.dataset.variable ?? ""}` === datasetKey;
    if (same) s.restoreViewState({ params: props.params, viewMode: "side-by-side" });
    else {
      const { id, variable } = props.params.dataset;
      void s.openDataset(variable ? { id, variable } : { id }, () => ({
        params: props.params,
        viewMode: "side-by-side",
      }));
    }
  }, [store, datasetKey, props.params]);

  useEffect(
    () => () => {
      stage.dispose();
      deps.dispose();
    },
    [stage, deps],
  );

  return (
    <StudyStoreProvider store={store}>
      <StageProvider stage={stage}>
        <Panel key={props.mode} panel={props.panel} initialMode={props.mode} />
      </StageProvider>
    </StudyStoreProvider>
  );
}
