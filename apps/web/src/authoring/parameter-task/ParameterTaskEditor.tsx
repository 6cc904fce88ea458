// The parameter task editor: the task's own field (the reference image's mode), and its scene made by doing the task in the study component's
// own workspace (the pieces the quiz player mounts: quiz/player/SceneWorkspace.tsx) with every control enabled.
// The author picks a data set, sets the panels up by hand, and takes the workspace's settings as the reference, the
// starting state or a variant's reference; the reference image is shown as the server renders it for students.
// The rubric editor and "Test this question" are mounted below (authoring/rubric/, authoring/question-test/).
import type { RenderParams } from "@volumevisual/quiz-schema";
import { sameDataset } from "@volumevisual/quiz-schema";
import { type ReactNode, useEffect, useRef, useState } from "react";
import { useLatest } from "../../lib/dom/use-latest.ts";
import { deepEqual } from "../../lib/equal/deep-equal.ts";
import { ControlPanel } from "../../study/controls/ControlPanel.tsx";
import { DatasetMenu } from "../../study/controls/DatasetMenu.tsx";
import { httpDatasetDeps } from "../../study/data/dataset-deps.ts";
import { RenderPanel } from "../../study/layout/RenderPanel.tsx";
import { createStage } from "../../study/layout/stage.ts";
import { StageProvider } from "../../study/layout/stage-context.tsx";
import { WorkspaceLayout } from "../../study/layout/WorkspaceLayout.tsx";
import { StudyStoreProvider, useStudy } from "../../study/store/context.tsx";
import { isSettled } from "../../study/store/load-state.ts";
import { createStudyStore, type StudyStore } from "../../study/store/study-store.ts";
import { ColorPickerDock, TransferFunctionDock } from "../../study/TransferFunctionDock.tsx";
import { QuestionTestPanel } from "../question-test/QuestionTestPanel.tsx";
import type { QuestionEditorProps } from "../question-props.ts";
import { RubricEditor } from "../rubric/RubricEditor.tsx";
import { ControlsPicker } from "./ControlsPicker.tsx";
import { DraftImage } from "./DraftImage.tsx";
import { FieldIssues, issuesUnder } from "./field-issues.tsx";
import { DVR_PANEL, SceneStates } from "./SceneStates.tsx";
import { parsedParams, withDataset, type Task } from "./task-edits.ts";
import { VariantList } from "./VariantList.tsx";
import "../../study/study.css";
import "../../study/controls/controls.css";
import "./parameter-task.css";

function makeWorkspace() {
  const deps = httpDatasetDeps();
  const store = createStudyStore({ deps, preferences: { showPipeline: false } });
  const stage = createStage(store, (status) => store.getState().setRendererStatus(status));
  return { deps, store, stage };
}

const datasetKey = (d: { id: string; variable?: string | null | undefined }) => `${d.id}/${d.variable ?? ""}`;

/** Opens the scene's data set with its starting state (or the data set's defaults while that is not valid). */
function openScene(store: StudyStore, q: Task): Promise<void> {
  const { id, variable } = q.scene.dataset;
  const initial = parsedParams(q.scene.initial);
  return store
    .getState()
    .openDataset(
      variable ? { id, variable } : { id },
      initial && sameDataset(initial.dataset, q.scene.dataset)
        ? () => ({ params: initial, viewMode: "side-by-side" })
        : undefined,
    );
}

function Workspace(props: { onChooseDataset: (id: string, variable: string | null) => void; notice: string | null }) {
  const status = useStudy((s) =>
    s.load.error ? "error" : isSettled(s.load, s.params?.isovalue ?? null) ? "ready" : "loading",
  );
  const error = useStudy((s) => s.load.error);
  return (
    <div className="vv-study vv-pt-workspace" data-status={status}>
      <WorkspaceLayout
        landmark={false}
        controlsLabel="Workspace controls"
        notices={
          error || props.notice ? (
            <>
              {error && (
                <p className="vv-notice vv-notice--error" role="alert">
                  {error}
                </p>
              )}
              {props.notice && (
                <p className="vv-notice vv-notice--info" role="status">
                  {props.notice}
                </p>
              )}
            </>
          ) : undefined
        }
        left={<RenderPanel id={DVR_PANEL} mode="dvr" title="Direct volume rendering" subtitle="GPU raycasting" />}
        right={<RenderPanel id="author-ir" mode="ir" title="Isosurface rendering" subtitle="Marching cubes" />}
        leftTools={<TransferFunctionDock />}
        rightTools={<ColorPickerDock />}
        controls={
          <ControlPanel
            header={
              <div className="vv-control-panel__top">
                <DatasetMenu onChoose={props.onChooseDataset} />
              </div>
            }
          />
        }
      />
    </div>
  );
}

/**
 * The task's own field besides those every question has (id, title, points, prompt, explanation and author's note,
 * which the quiz editor shows for every kind: editor/QuestionEditor.tsx): the reference image's mode.
 */
function ReferenceImageField({ question: q, onChange }: QuestionEditorProps<"parameter-task">) {
  return (
    <label className="vv-pt-field vv-pt-field--small">
      Reference image shown to students
      <select
        value={q.referenceImage ?? "dvr"}
        onChange={(e) => onChange({ ...q, referenceImage: e.currentTarget.value as "dvr" | "ir" | "none" })}
      >
        <option value="dvr">Direct volume rendering</option>
        <option value="ir">Isosurface rendering</option>
        <option value="none">None</option>
      </select>
    </label>
  );
}

function ReferencePreview({ question: q, field }: { question: Task; field: ReactNode }) {
  const mode = q.referenceImage ?? "dvr";
  return (
    <section className="vv-pt-section" aria-labelledby={`refimg-${q.id}`}>
      <h3 id={`refimg-${q.id}`}>The reference image as students see it</h3>
      {field}
      {mode === "none" ? (
        <p className="vv-muted">Students see no reference image: the prompt alone says what to set up.</p>
      ) : (
        <DraftImage
          params={q.reference}
          mode={mode}
          size={512}
          alt="The reference image, rendered by the server as students will see it"
          className="vv-pt-refimage"
        />
      )}
    </section>
  );
}

function Editor(props: QuestionEditorProps<"parameter-task"> & { store: StudyStore }) {
  const { question: q, onChange, issues, store } = props;
  const latest = useLatest(q);
  const opened = useRef<string | null>(null);
  const [moved, setMoved] = useState<{ before: Task; after: Task } | null>(null);
  const current = useStudy((s) => s.params);
  const ready = useStudy(
    (s) => s.params !== null && s.load.params === "ready" && sameDataset(s.params.dataset, q.scene.dataset),
  );

  // The workspace follows the question: another question, or its data set changed from outside (an undo).
  const sceneKey = `${q.id}|${datasetKey(q.scene.dataset)}`;
  useEffect(() => {
    if (opened.current === sceneKey) return;
    opened.current = sceneKey;
    void openScene(store, latest.current);
  }, [sceneKey, store, latest]);

  const show = (params: RenderParams) => store.getState().restoreViewState({ params, viewMode: "side-by-side" });

  const chooseDataset = async (id: string, variable: string | null) => {
    const previous = latest.current;
    // Back to the task's own data set (after another failed to load): its settings as they are, nothing reset.
    if (sameDataset(variable ? { id, variable } : { id }, previous.scene.dataset)) {
      opened.current = `${previous.id}|${datasetKey(previous.scene.dataset)}`;
      await openScene(store, previous);
      return;
    }
    await store.getState().openDataset(variable ? { id, variable } : { id });
    const s = store.getState();
    if (!s.params || s.load.datasetId !== id || s.load.params !== "ready") return;
    const next = withDataset(latest.current, s.params);
    opened.current = `${next.id}|${datasetKey(next.scene.dataset)}`;
    setMoved({ before: previous, after: next });
    onChange(next);
  };
  // The undo is offered until the next edit of the task.
  const undoable = moved !== null && deepEqual(q, moved.after) ? moved.before : null;
  const undoDataset = () => {
    if (!undoable) return;
    setMoved(null);
    onChange(undoable);
  };
  const notice = undoable
    ? `The task is now on ${q.scene.dataset.id}: its reference and starting state are the data set's defaults${undoable.variants?.length ? " and its variants are gone" : ""}.`
    : null;

  return (
    <div className="vv-pt-editor" data-testid="parameter-task-editor">
      <section className="vv-pt-section" aria-label="Scene">
        <h3>Scene: do the task in the workspace</h3>
        <p className="vv-muted vv-pt-hint">
          Pick the data set, set the panels up by hand with every control, then take the workspace&apos;s settings as
          the reference or the starting state.
        </p>
        {undoable && (
          <p className="vv-pt-actions" role="status">
            <button type="button" className="vv-button vv-button--small" onClick={undoDataset}>
              Undo the data set change
            </button>
          </p>
        )}
        <Workspace onChooseDataset={(id, v) => void chooseDataset(id, v)} notice={notice} />
        <FieldIssues issues={[...issuesUnder(issues, "scene"), ...issuesUnder(issues, "reference")]} />
        <SceneStates question={q} onChange={onChange} show={show} ready={ready} />
        <ControlsPicker question={q} onChange={onChange} />
      </section>
      <ReferencePreview question={q} field={<ReferenceImageField {...props} />} />
      <VariantList question={q} onChange={onChange} issues={issues} show={show} ready={ready} />
      <section className="vv-pt-section" aria-label="Rubric">
        <RubricEditor question={q} onChange={onChange} current={current} issues={issues} />
      </section>
      <section className="vv-pt-section" aria-label="Test this question">
        <QuestionTestPanel quizId={props.quizId} question={q} />
      </section>
    </div>
  );
}

export function ParameterTaskEditor(props: QuestionEditorProps<"parameter-task">) {
  const [workspace] = useState(makeWorkspace);
  const { store, stage, deps } = workspace;
  // Disposed a moment after unmounting, so React's development double mount (StrictMode) keeps a live stage.
  const disposal = useRef<ReturnType<typeof setTimeout> | undefined>(undefined);
  useEffect(() => {
    clearTimeout(disposal.current);
    return () => {
      disposal.current = setTimeout(() => {
        stage.dispose();
        deps.dispose();
      }, 0);
    };
  }, [stage, deps]);
  return (
    <StudyStoreProvider store={store}>
      <StageProvider stage={stage}>
        <Editor {...props} store={store} />
      </StageProvider>
    </StudyStoreProvider>
  );
}
