// Messages between the page (local-client.ts) and the pipeline worker (local-worker.ts). Large arrays travel as
// transferred buffers, never copied on the main thread.
import type { RawGuess, Vec3, VoxelArray, VoxelType } from "@volumevisual/volume";
import type { LocalMeta } from "./local-db.ts";
import type { RawLayout } from "./open-files.ts";

export const LOCAL_STEPS = ["read", "parse", "stats", "similarity", "meshes", "save"] as const;
export type LocalStep = (typeof LOCAL_STEPS)[number];

export type LocalRequest =
  | { type: "open"; files: File[]; raw?: RawLayout; downsample?: number; maxBytes?: number }
  | { type: "load"; id: string }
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

export type LocalResponse =
  | { type: "progress"; step: LocalStep; fraction: number; detail?: string }
  | { type: "needs-raw"; name: string; bytes: number; guesses: RawGuess[] }
  | { type: "needs-downsample"; name: string; dims: Vec3; voxelType: VoxelType; bytes: number; halvings: number }
  | { type: "ready"; meta: LocalMeta }
  /** `code` is a VolumeError code where the importers gave one. */
  | { type: "error"; code: string | null; message: string; notFound?: boolean }
  | { type: "volume"; volume: TransferredVolume }
  | { type: "mesh"; id: number; mesh: TransferredMesh }
  | { type: "mesh-error"; id: number; message: string };
