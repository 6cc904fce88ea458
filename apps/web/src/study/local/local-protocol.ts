// Messages between the page (local-client.ts) and the pipeline worker (local-worker.ts). Large arrays travel as
// transferred buffers, never copied on the main thread. A processed volume is "opened" (its voxels, statistics and a
// view still building) as soon as it is parsed, and "ready" (the whole LocalMeta, saved) once the similarity map,
// representatives and meshes are done.
import type { DatasetStats, DatasetView } from "@volumevisual/quiz-schema";
import type { RawGuess, Vec3, VoxelArray, VoxelType } from "@volumevisual/volume";
import type { LocalMeta } from "./local-db.ts";
import type { RawLayout } from "./open-files.ts";

export const LOCAL_STEPS = ["read", "parse", "stats", "similarity", "meshes", "save"] as const;
export type LocalStep = (typeof LOCAL_STEPS)[number];

export type LocalRequest =
  | { type: "open"; files: File[]; raw?: RawLayout; downsample?: number; maxBytes?: number }
  | { type: "load"; id: string }
  /** Stops the similarity map, representatives and meshes; the opened volume stays served. */
  | { type: "cancel" }
  /** The page has drawn the opened volume: the build may take every core now (local-worker.ts SHOWN_WAIT_MS). */
  | { type: "shown" }
  | { type: "volume" }
  | { type: "mesh"; id: number; index: number }
  | { type: "extract"; id: number; isovalue: number };

export interface TransferredVolume {
  dims: Vec3;
  spacing: Vec3;
  origin: Vec3;
  type: VoxelType;
  range: [number, number];
  data: VoxelArray;
}

export interface TransferredMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** What the page needs to show a volume before its similarity map: the view says `build.state: "building"`. */
export interface LocalOpened {
  id: string;
  name: string;
  view: DatasetView;
  stats: DatasetStats;
}

export type LocalResponse =
  | { type: "progress"; step: LocalStep; fraction: number; detail?: string }
  | { type: "needs-raw"; name: string; bytes: number; guesses: RawGuess[] }
  | { type: "needs-downsample"; name: string; dims: Vec3; voxelType: VoxelType; bytes: number; halvings: number }
  /** The volume is parsed: shown at once, while the rest of the pipeline goes on in the same worker. */
  | { type: "opened"; opened: LocalOpened; volume: TransferredVolume }
  | { type: "ready"; meta: LocalMeta }
  /**
   * `code` is a VolumeError code where the importers gave one. `build`: the pipeline after "opened" stopped
   * (`cancelled`, or failed), and the opened volume is still served.
   */
  | {
      type: "error";
      code: string | null;
      message: string;
      notFound?: boolean;
      build?: { cancelled: boolean };
    }
  | { type: "volume"; volume: TransferredVolume }
  | { type: "mesh"; id: number; mesh: TransferredMesh }
  | { type: "mesh-error"; id: number; message: string };
