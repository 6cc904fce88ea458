// Performance marks where the study's frames are drawn, so a bench (e2e/bench/study-first-hour.spec.ts) and the
// browser's profiler see when a person first sees the data set: "vv:study:dvr-frame" once per volume,
// "vv:study:ir-frame" once per mesh, each with the data set, variable and (for IR) the isovalue in `detail`.
import type { StudyState } from "../store/study-store.ts";

export interface FrameMarker {
  /** After a frame was drawn with this volume and mesh on the viewer. */
  drawn(s: StudyState, volume: unknown, mesh: unknown): void;
}

export function createFrameMarker(): FrameMarker {
  let markedVolume: unknown = null;
  let markedMesh: unknown = null;
  return {
    drawn(s, volume, mesh) {
      if (typeof performance.mark !== "function") return;
      const where = { dataset: s.dataset?.id ?? null, variable: s.variable?.id ?? null };
      if (volume && volume !== markedVolume) {
        markedVolume = volume;
        performance.mark("vv:study:dvr-frame", { detail: where });
      }
      if (mesh && mesh !== markedMesh) {
        markedMesh = mesh;
        performance.mark("vv:study:ir-frame", {
          detail: { ...where, isovalue: s.load.mesh.isovalue, source: s.load.mesh.source },
        });
      }
    },
  };
}
