// The page's side of the local pipeline: starts a pipeline worker (local-worker.ts) per job, reports its progress,
// cancels by terminating it, and, from the moment the volume is parsed ("opened"), keeps that worker as the session
// that serves the volume's copies and meshes while it goes on building the similarity map and representatives
// (`built`, `watch`, `cancelBuild`). Nothing here touches voxels: they arrive as transferred buffers.
import { createVolume, type RawGuess, type Vec3, type Volume, type VoxelType } from "@volumevisual/volume";
import type { IsoMesh } from "@volumevisual/renderer";
import type { LocalMeta } from "./local-db.ts";
import type { LocalOpened, LocalRequest, LocalResponse, LocalStep, TransferredVolume } from "./local-protocol.ts";
import type { RawLayout } from "./open-files.ts";

export interface LocalProgress {
  step: LocalStep;
  fraction: number;
  detail?: string;
}

export type LocalOutcome =
  /** Parsed and shown; `session.built` settles when the rest of the pipeline does. */
  | { kind: "opened"; session: LocalSession }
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

/**
 * A worker holding one volume: copies of it, its representative meshes, marching cubes; and, for a volume just
 * dropped, the rest of its pipeline still running (`meta` is null and `built` pending until it is done).
 */
export class LocalSession {
  readonly id: string;
  /** What was known when the volume was parsed (for a saved volume, all of it). */
  readonly opened: LocalOpened;
  /** The whole record once built (and saved in My volumes); null while building. */
  meta: LocalMeta | null;
  /** The pipeline's last progress while building. */
  progress: { step: LocalStep; fraction: number; detail?: string } | null = null;
  /** Resolves with the whole record; rejects with an AbortError when cancelled or closed, else with the failure. */
  readonly built: Promise<LocalMeta>;
  private settleBuilt: { resolve: (m: LocalMeta) => void; reject: (e: Error) => void } | null = null;
  private listeners = new Set<(p: LocalProgress) => void>();
  private early: Volume | null;
  private nextId = 0;
  private pending = new Map<number, { resolve: (m: IsoMesh) => void; reject: (e: Error) => void }>();
  private latestExtract = 0;
  private volumeWaiters: { resolve: (v: Volume) => void; reject: (e: Error) => void }[] = [];
  private disposed = false;

  constructor(
    start: { opened: LocalOpened; meta: LocalMeta | null; volume?: TransferredVolume },
    private readonly worker: Worker,
  ) {
    this.id = start.opened.id;
    this.opened = start.opened;
    this.meta = start.meta;
    this.early = start.volume ? createVolume(start.volume) : null;
    this.built = start.meta
      ? Promise.resolve(start.meta)
      : new Promise<LocalMeta>((resolve, reject) => (this.settleBuilt = { resolve, reject }));
    // Whoever waits on it sees the failure; nobody waiting is not an error.
    this.built.catch(() => undefined);
    worker.onmessage = (e: MessageEvent<LocalResponse>) => this.receive(e.data);
    worker.onerror = (e) => this.fail(new Error(`the local volume worker failed: ${e.message}`));
  }

  /** Calls `listener` with each progress report of the build; returns the unsubscribe. */
  watch(listener: (p: LocalProgress) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The page has drawn this volume: its build need not leave the cores to the first frame any longer. */
  shown() {
    if (this.settleBuilt && !this.disposed) this.worker.postMessage({ type: "shown" } satisfies LocalRequest);
  }

  /** Stops the similarity map and meshes; the volume stays open and served. */
  cancelBuild() {
    if (this.settleBuilt && !this.disposed) this.worker.postMessage({ type: "cancel" } satisfies LocalRequest);
  }

  private endBuild(outcome: { meta: LocalMeta } | { error: Error }) {
    const settle = this.settleBuilt;
    this.settleBuilt = null;
    this.listeners.clear();
    if (!settle) return;
    if ("meta" in outcome) {
      this.meta = outcome.meta;
      settle.resolve(outcome.meta);
    } else settle.reject(outcome.error);
  }

  private receive(m: LocalResponse) {
    if (m.type === "progress") {
      const p = { step: m.step, fraction: m.fraction, ...(m.detail ? { detail: m.detail } : {}) };
      this.progress = p;
      for (const l of this.listeners) l(p);
    } else if (m.type === "ready") this.endBuild({ meta: m.meta });
    else if (m.type === "error" && m.build)
      this.endBuild({ error: m.build.cancelled ? aborted() : new LocalVolumeError(null, m.message) });
    else if (m.type === "volume") {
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
    this.endBuild({ error: err });
    for (const w of this.volumeWaiters.splice(0)) w.reject(err);
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
  }

  private send(request: LocalRequest) {
    if (this.disposed) throw new Error("this local volume was closed");
    this.worker.postMessage(request);
  }

  volume(): Promise<Volume> {
    // The copy that came with "opened" serves the first request without a round trip to the busy worker.
    const early = this.early;
    this.early = null;
    if (early) return Promise.resolve(early);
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
    this.early = null;
    this.endBuild({ error: aborted() });
    this.fail(new Error("this local volume was closed"));
    this.worker.terminate();
  }
}

export interface LocalJob {
  promise: Promise<LocalOutcome>;
  cancel(): void;
}

/**
 * Runs the pipeline on dropped files up to "opened"; `cancel` stops it at once (the promise rejects with an
 * AbortError). After that the session carries on (LocalSession.built, cancelBuild).
 */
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
      else if (m.type === "opened")
        finish(
          () =>
            resolve({
              kind: "opened",
              session: new LocalSession({ opened: m.opened, meta: null, volume: m.volume }, worker),
            }),
          true,
        );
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
      if (m.type === "ready")
        resolve(
          new LocalSession(
            { opened: { id: m.meta.id, name: m.meta.name, view: m.meta.view, stats: m.meta.stats }, meta: m.meta },
            worker,
          ),
        );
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
