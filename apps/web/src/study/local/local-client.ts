// The page's side of the local pipeline: starts a pipeline worker (local-worker.ts) per job, reports its progress,
// cancels by terminating it, and keeps the finished worker as the session that serves that volume's copies and
// meshes. Nothing here touches voxels: they arrive as transferred buffers.
import { createVolume, type RawGuess, type Vec3, type Volume, type VoxelType } from "@volumevisual/volume";
import type { IsoMesh } from "@volumevisual/renderer";
import type { LocalMeta } from "./local-db.ts";
import type { LocalRequest, LocalResponse, LocalStep } from "./local-protocol.ts";
import type { RawLayout } from "./open-files.ts";

export interface LocalProgress {
  step: LocalStep;
  fraction: number;
  detail?: string;
}

export type LocalOutcome =
  | { kind: "ready"; meta: LocalMeta; session: LocalSession }
  | { kind: "needs-raw"; name: string; bytes: number; guesses: RawGuess[] }
  | { kind: "needs-downsample"; name: string; dims: Vec3; voxelType: VoxelType; bytes: number; halvings: number };

/** A failure of the pipeline: the importer's VolumeError code (or null) and its message. */
export class LocalVolumeError extends Error {
  override name = "LocalVolumeError";
  constructor(
    readonly code: string | null,
    message: string,
    readonly notFound = false,
  ) {
    super(message);
  }
}

export type WorkerFactory = () => Worker;
export const defaultWorker: WorkerFactory = () =>
  new Worker(new URL("./local-worker.ts", import.meta.url), { type: "module", name: "vv-local-pipeline" });

const aborted = () => new DOMException("cancelled", "AbortError");

/** A worker holding one processed volume: copies of it, its representative meshes, marching cubes. */
export class LocalSession {
  private nextId = 0;
  private pending = new Map<number, { resolve: (m: IsoMesh) => void; reject: (e: Error) => void }>();
  private latestExtract = 0;
  private volumeWaiters: { resolve: (v: Volume) => void; reject: (e: Error) => void }[] = [];
  private disposed = false;

  constructor(
    readonly meta: LocalMeta,
    private readonly worker: Worker,
  ) {
    worker.onmessage = (e: MessageEvent<LocalResponse>) => this.receive(e.data);
    worker.onerror = (e) => this.fail(new Error(`the local volume worker failed: ${e.message}`));
  }

  private receive(m: LocalResponse) {
    if (m.type === "volume") {
      const v = createVolume(m.volume);
      for (const w of this.volumeWaiters.splice(0)) w.resolve(v);
    } else if (m.type === "mesh" || m.type === "mesh-error") {
      const p = this.pending.get(m.id);
      this.pending.delete(m.id);
      if (!p) return;
      if (m.type === "mesh") p.resolve(m.mesh);
      else p.reject(new Error(m.message));
    } else if (m.type === "error") this.fail(new LocalVolumeError(m.code, m.message));
  }

  private fail(err: Error) {
    for (const w of this.volumeWaiters.splice(0)) w.reject(err);
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
  }

  private send(request: LocalRequest) {
    if (this.disposed) throw new Error("this local volume was closed");
    this.worker.postMessage(request);
  }

  volume(): Promise<Volume> {
    return new Promise((resolve, reject) => {
      this.volumeWaiters.push({ resolve, reject });
      this.send({ type: "volume" });
    });
  }

  mesh(index: number): Promise<IsoMesh> {
    const id = ++this.nextId;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.send({ type: "mesh", id, index });
    });
  }

  /** The newest request wins: an older one still waiting rejects with an AbortError. */
  extract(isovalue: number): Promise<IsoMesh> {
    const id = ++this.nextId;
    const older = this.latestExtract;
    this.latestExtract = id;
    const prev = this.pending.get(older);
    if (prev) {
      this.pending.delete(older);
      prev.reject(aborted());
    }
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.send({ type: "extract", id, isovalue });
    });
  }

  dispose() {
    this.disposed = true;
    this.fail(new Error("this local volume was closed"));
    this.worker.terminate();
  }
}

export interface LocalJob {
  promise: Promise<LocalOutcome>;
  cancel(): void;
}

/** Runs the pipeline on dropped files; `cancel` stops it at once (the promise rejects with an AbortError). */
export function processLocalFiles(
  files: File[],
  options: { raw?: RawLayout; downsample?: number; maxBytes?: number },
  onProgress: (p: LocalProgress) => void,
  createWorker: WorkerFactory = defaultWorker,
): LocalJob {
  const worker = createWorker();
  let settle: ((err: Error) => void) | null = null;
  const promise = new Promise<LocalOutcome>((resolve, reject) => {
    let finished = false;
    const finish = (then: () => void, keep = false) => {
      finished = true;
      if (!keep) worker.terminate();
      then();
    };
    settle = (err) => !finished && finish(() => reject(err));
    worker.onmessage = (e: MessageEvent<LocalResponse>) => {
      const m = e.data;
      if (finished) return;
      if (m.type === "progress")
        onProgress({ step: m.step, fraction: m.fraction, ...(m.detail ? { detail: m.detail } : {}) });
      else if (m.type === "needs-raw")
        finish(() => resolve({ kind: "needs-raw", name: m.name, bytes: m.bytes, guesses: m.guesses }));
      else if (m.type === "needs-downsample")
        finish(() =>
          resolve({
            kind: "needs-downsample",
            name: m.name,
            dims: m.dims,
            voxelType: m.voxelType,
            bytes: m.bytes,
            halvings: m.halvings,
          }),
        );
      else if (m.type === "ready")
        finish(() => resolve({ kind: "ready", meta: m.meta, session: new LocalSession(m.meta, worker) }), true);
      else if (m.type === "error") finish(() => reject(new LocalVolumeError(m.code, m.message)));
    };
    worker.onerror = (e) => {
      e.preventDefault();
      settle?.(new LocalVolumeError(null, `the volume could not be processed: ${e.message || "the worker stopped"}`));
    };
  });
  worker.postMessage({ type: "open", files, ...options } satisfies LocalRequest);
  return { promise, cancel: () => settle?.(aborted()) };
}

/** A session for a volume saved in My volumes (a bookmark, a reload); rejects with notFound when it is not there. */
export function loadLocalSession(id: string, createWorker: WorkerFactory = defaultWorker): Promise<LocalSession> {
  const worker = createWorker();
  return new Promise((resolve, reject) => {
    worker.onmessage = (e: MessageEvent<LocalResponse>) => {
      const m = e.data;
      if (m.type === "ready") resolve(new LocalSession(m.meta, worker));
      else if (m.type === "error") {
        worker.terminate();
        reject(new LocalVolumeError(m.code, m.message, m.notFound ?? false));
      }
    };
    worker.onerror = (e) => {
      worker.terminate();
      reject(new LocalVolumeError(null, e.message || "the local volume worker failed"));
    };
    worker.postMessage({ type: "load", id } satisfies LocalRequest);
  });
}
