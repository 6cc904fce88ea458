// The study page's local-volume wiring in one place: the routing deps (local ids to the pipeline worker's session,
// the rest to the server), the panel's store, and the bench's "vv:local:first-dvr-frame" mark, set on the first
// frame the stage draws (layout/frame-marks.ts "vv:study:dvr-frame") of a volume that was just dropped, which also
// tells that volume's worker to go on with its similarity map.
import { navigate } from "../../router/router.tsx";
import { studyPath } from "../../router/routes.ts";
import type { DatasetDeps } from "../data/dataset-deps.ts";
import { LocalVolumes, routingDatasetDeps } from "./local-deps.ts";
import { localVolumeLimit } from "./local-limit.ts";
import { createLocalPanelStore, type LocalPanelStore } from "./local-store.ts";

export interface LocalStudy {
  deps: DatasetDeps;
  panel: LocalPanelStore;
  dispose(): void;
}

export function createLocalStudy(remote: DatasetDeps): LocalStudy {
  const volumes = new LocalVolumes();
  let awaitingFrame: string | null = null;
  const panel = createLocalPanelStore({
    volumes,
    maxBytes: localVolumeLimit(),
    onReady: (id) => {
      awaitingFrame = id;
      navigate(studyPath(id));
    },
    onRemoved: (id) => {
      if (window.location.pathname === studyPath(id)) navigate(studyPath(null));
    },
  });
  let observer: PerformanceObserver | null = null;
  if (typeof PerformanceObserver !== "undefined") {
    observer = new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) {
        const detail = (entry as PerformanceMark).detail as { dataset?: string } | null;
        if (entry.name === "vv:study:dvr-frame" && awaitingFrame && detail?.dataset === awaitingFrame) {
          const id = awaitingFrame;
          awaitingFrame = null;
          performance.mark("vv:local:first-dvr-frame", { detail: { dataset: id } });
          // Its similarity map waits for this frame before it takes every core (local-worker.ts SHOWN_WAIT_MS).
          void volumes.session(id).then(
            (s) => s.shown(),
            () => undefined,
          );
        }
      }
    });
    try {
      observer.observe({ type: "mark" });
    } catch {
      observer = null;
    }
  }
  return {
    deps: routingDatasetDeps(remote, volumes),
    panel,
    dispose: () => {
      observer?.disconnect();
      volumes.dispose();
    },
  };
}
