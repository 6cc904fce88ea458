// Performance marks where the study's frames are drawn, so a bench (e2e/bench/study-first-hour.spec.ts) and the
// browser's profiler see when a person first sees the data set: "vv:study:dvr-frame" once per volume,
// "vv:study:ir-frame" once per mesh, each with the data set, variable and (for IR) the isovalue and the level of
// detail drawn ("coarse" while the full mesh streams in, then "full": data/mesh-levels.ts) in `detail`.
import type { StudyState } from "../store/study-store.ts";

export interface FrameMarker {
  /** After a frame was drawn with this volume and mesh on the viewer, in `ms` (CPU side, the viewer's onFrame). */
  drawn(s: StudyState, volume: unknown, mesh: unknown, ms?: number): void;
}

export function createFrameMarker(): FrameMarker {
  let markedVolume: unknown = null;
  let markedMesh: unknown = null;
  return {
    drawn(s, volume, mesh, ms) {
      if (typeof performance.mark !== "function") return;
      const where = { dataset: s.dataset?.id ?? null, variable: s.variable?.id ?? null };
      // Without params the viewer lays out no panel: a frame then shows nothing of the volume yet.
      if (volume && volume !== markedVolume && s.params) {
        markedVolume = volume;
        // The first frame's own time (texture upload and shader waits included) says how much of the wait it was.
        performance.mark("vv:study:dvr-frame", { detail: { ...where, frameMs: ms ?? null } });
      }
      if (mesh && mesh !== markedMesh) {
        markedMesh = mesh;
        performance.mark("vv:study:ir-frame", {
          detail: {
            ...where,
            isovalue: s.load.mesh.isovalue,
            source: s.load.mesh.source,
            level: s.load.mesh.level ?? "full",
          },
        });
      }
    },
  };
}
