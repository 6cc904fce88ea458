// What the loading of a data set looks like to people: each part's progress, and whether the
// panels show the current data set completely. Pure, so the overlay, the status line and the tests agree.
import type { ByteProgress } from "../data/http.ts";

export type PartStatus = "idle" | "loading" | "ready" | "error";

export interface VolumeLoad {
  status: PartStatus;
  progress: ByteProgress | null;
  error: string | null;
}

export interface DerivedLoad {
  /** The histogram and similarity map: "building" while the server prepares them. */
  status: "idle" | "loading" | "building" | "ready" | "error";
  stage: string | null;
  fraction: number | null;
  message: string | null;
}

export interface MeshLoad {
  status: PartStatus;
  isovalue: number | null;
  source: "prebuilt" | "worker" | null;
  /** Which level of detail is on screen (data/mesh-levels.ts): "coarse" while the full mesh streams in. */
  level: "coarse" | "full" | null;
  progress: ByteProgress | null;
  error: string | null;
}

export interface LoadState {
  /** Increases with every data set opened; work for an older one is dropped. */
  generation: number;
  datasetId: string | null;
  variableId: string | null;
  /** A failure that leaves nothing to show (unknown data set, server unreachable). */
  error: string | null;
  params: PartStatus;
  volume: VolumeLoad;
  derived: DerivedLoad;
  mesh: MeshLoad;
  /** Said once above the panels: parts of a link that were not understood, a variable that does not exist. */
  notices: string[];
}

export const idleLoad = (generation = 0): LoadState => ({
  generation,
  datasetId: null,
  variableId: null,
  error: null,
  params: "idle",
  volume: { status: "idle", progress: null, error: null },
  derived: { status: "idle", stage: null, fraction: null, message: null },
  mesh: { status: "idle", isovalue: null, source: null, level: null, progress: null, error: null },
  notices: [],
});

/** Everything the panels need for the current state is on screen (what e2e tests wait for: data-status). */
export function isSettled(load: LoadState, isovalue: number | null): boolean {
  if (load.error || load.params !== "ready") return false;
  if (load.volume.status !== "ready") return false;
  if (load.derived.status !== "ready" && load.derived.status !== "error") return false;
  if (load.mesh.status === "error") return true;
  return load.mesh.status === "ready" && load.mesh.isovalue === isovalue;
}

const STAGES: Record<string, string> = {
  starting: "starting",
  load: "reading the volume",
  stats: "computing the histogram",
  similarity: "computing the isosurface similarity map",
  meshes: "extracting the representative isosurfaces",
  write: "saving",
};

export function stageLabel(stage: string | null): string {
  return stage ? (STAGES[stage] ?? stage) : "waiting for its turn";
}

/** 0-1 for a byte download; null when the size is unknown. */
export function byteFraction(p: ByteProgress | null): number | null {
  if (!p || p.total === null || p.total <= 0) return null;
  return Math.min(1, p.received / p.total);
}
