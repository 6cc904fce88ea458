// The study component (paper section 4, Figure 1): /study/<datasetId> with the view state in the query.
// Wires the store, the render stage and the address together, and fills the workspace layout with the two
// panels, the transfer function editor and color picker, and the control panel.
import { useEffect, useState } from "react";
import { historyKeyAction } from "../components/transfer-function/index.ts";
import { Link, navigate } from "../router/router.tsx";
import { studyPath } from "../router/routes.ts";
import { ControlPanel } from "./controls/ControlPanel.tsx";
import { ShareVolumePanel } from "./course-volumes/ShareVolumePanel.tsx";
import { DatasetMenu } from "./controls/DatasetMenu.tsx";
import { httpDatasetDeps } from "./data/dataset-deps.ts";
import { createLocalStudy, type LocalStudy } from "./local/local-study.ts";
import { LocalDropZone } from "./local/LocalDropZone.tsx";
import { LocalVolumePanel } from "./local/LocalVolumePanel.tsx";
import { RenderPanel } from "./layout/RenderPanel.tsx";
import { createStage } from "./layout/stage.ts";
import { StageProvider } from "./layout/stage-context.tsx";
import { WorkspaceLayout } from "./layout/WorkspaceLayout.tsx";
import { loadPreferences, savePreferences, tourRecord } from "./persist.ts";
import { StudyStoreProvider, useStudy } from "./store/context.tsx";
import { isSettled } from "./store/load-state.ts";
import { createStudyStore, type StudyStore } from "./store/study-store.ts";
import { StudyToolbar } from "./StudyToolbar.tsx";
import { Tour } from "./tour/Tour.tsx";
import { ColorPickerDock, TransferFunctionDock } from "./TransferFunctionDock.tsx";
import { useStudyUrl } from "./use-study-url.ts";
import "./study.css";
import "./controls/controls.css";

function makeStudy(): {
  store: StudyStore;
  dispose: () => void;
  stage: ReturnType<typeof createStage>;
  local: LocalStudy;
} {
  // Local volumes (study/local/) are served beside the server's data sets by one routing DatasetDeps.
  const local = createLocalStudy(httpDatasetDeps());
  const deps = local.deps;
  const store = createStudyStore({ deps, preferences: loadPreferences() });
  const stage = createStage(store, (status) => store.getState().setRendererStatus(status));
  return { store, stage, local, dispose: () => (deps.dispose(), local.dispose()) };
}

function Notices() {
  const notices = useStudy((s) => s.load.notices);
  const renderer = useStudy((s) => s.renderer);
  const catalogueError = useStudy((s) => s.catalogue.error);
  if (notices.length === 0 && renderer.state !== "unavailable" && !catalogueError) return null;
  return (
    <>
      {catalogueError && (
        <p className="vv-notice vv-notice--error" role="alert">
          The data sets could not be listed: {catalogueError}
        </p>
      )}
      {renderer.state === "unavailable" && (
        <p className="vv-notice" role="alert">
          This browser cannot draw the 3D panels itself: WebGL2 is not available (it may be turned off, or the graphics
          driver is blocked). You see pictures rendered by the server instead; they follow every change a moment later.
          For live rendering, use a current Chrome, Edge, Firefox or Safari with hardware acceleration on.
        </p>
      )}
      {notices.map((n) => (
        <p key={n} className="vv-notice vv-notice--info" role="status">
          {n}
        </p>
      ))}
    </>
  );
}

function PanelLinks() {
  const startTour = useStudy((s) => s.startTour);
  return (
    <p className="vv-control-links">
      <Link href="/about">About</Link>
      <button type="button" className="vv-linklike" onClick={startTour}>
        Help
      </button>
    </p>
  );
}

function Workspace({ local }: { local: LocalStudy }) {
  const viewMode = useStudy((s) => s.viewMode);
  const datasetId = useStudy((s) => s.load.datasetId);
  const status = useStudy((s) =>
    s.load.error ? "error" : isSettled(s.load, s.params?.isovalue ?? null) ? "ready" : "loading",
  );
  const chooseDataset = (id: string, variable: string | null) =>
    navigate(studyPath(id, variable ? `var=${encodeURIComponent(variable)}` : ""));
  return (
    <div className="vv-study" data-status={status}>
      <WorkspaceLayout
        toolbar={<StudyToolbar />}
        notices={<Notices />}
        left={
          <RenderPanel
            id="dvr"
            mode={viewMode === "superimposed" ? "superimposed" : "dvr"}
            title="Direct volume rendering"
            subtitle={viewMode === "superimposed" ? "with the isosurface inside" : "GPU raycasting"}
            tourId="dvr-panel"
          />
        }
        right={
          <RenderPanel id="ir" mode="ir" title="Isosurface rendering" subtitle="Marching cubes" tourId="ir-panel" />
        }
        leftTools={<TransferFunctionDock />}
        rightTools={<ColorPickerDock />}
        controls={
          <ControlPanel
            header={
              <div className="vv-control-panel__top">
                <DatasetMenu onChoose={chooseDataset} />
                <LocalVolumePanel store={local.panel} currentId={datasetId} onOpen={(id) => chooseDataset(id, null)} />
                <ShareVolumePanel />
                <PanelLinks />
              </div>
            }
          />
        }
      />
      <LocalDropZone store={local.panel} />
      <Tour />
    </div>
  );
}

export default function StudyPage({ datasetId }: { datasetId: string | null }) {
  const [study] = useState(makeStudy);
  const { store, stage } = study;
  useStudyUrl(store, datasetId);

  useEffect(() => {
    // Preferences outlive the page; the tour starts by itself on a first visit.
    const unsubscribe = store.subscribe((s, prev) => {
      if (s.openGroups !== prev.openGroups || s.showPipeline !== prev.showPipeline)
        savePreferences({ openGroups: s.openGroups, showPipeline: s.showPipeline });
    });
    if (tourRecord() === null && store.getState().tourStep === null) store.getState().startTour();
    return unsubscribe;
  }, [store]);

  useEffect(() => {
    // Ctrl+Z anywhere on the page undoes the last transfer function edit (the editor handles it inside itself).
    const onKey = (e: KeyboardEvent) => {
      const t = e.target as HTMLElement | null;
      if (t?.closest("input, textarea, select, [contenteditable], .vv-tf")) return;
      const action = historyKeyAction(e);
      if (!action) return;
      e.preventDefault();
      if (action === "undo") store.getState().undoTransferFunction();
      else store.getState().redoTransferFunction();
    };
    window.addEventListener("keydown", onKey);
    return () => window.removeEventListener("keydown", onKey);
  }, [store]);

  useEffect(() => () => study.dispose(), [study]);

  return (
    <StudyStoreProvider store={store}>
      <StageProvider stage={stage}>
        <Workspace local={study.local} />
      </StageProvider>
    </StudyStoreProvider>
  );
}
