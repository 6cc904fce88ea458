// Messages between the study page and its prebuilt mesh worker (mesh-worker.ts, mesh-client.ts).
export type MeshWorkerRequest =
  { id: number; kind: "fetch"; url: string; expected: number | null } | { id: number; kind: "cancel" };

export type MeshWorkerReply =
  | { id: number; kind: "progress"; received: number; total: number | null }
  | {
      id: number;
      kind: "mesh";
      positions: Float32Array;
      normals: Float32Array;
      indices: Uint32Array;
      /** When the request started, its last byte arrived and it was decoded (ms since the epoch, for marks). */
      timing: MeshTiming;
    }
  | { id: number; kind: "error"; message: string };

export interface MeshTiming {
  requested: number;
  received: number;
  decoded: number;
}
