// The study store's DatasetDeps for local volumes (ids "local:<sha>"), answered from the pipeline worker's
// session and IndexedDB instead of the server, and the routing deps that send local ids here and everything else to
// httpDatasetDeps, so the dataset slice's ordering and cancellation rules apply to both unchanged. A volume just
// dropped is answered while its pipeline still runs: its view says "building" with the pipeline's progress (as a
// server build's does), the statistics are there at once, and the similarity map waits for the pipeline.
import { renderParamsFromDefaults, type DatasetView, type RenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import type { DatasetDeps } from "../data/dataset-deps.ts";
import type { BuildWait } from "../data/http.ts";
import {
  loadLocalSession,
  LocalVolumeError,
  type LocalSession,
  type WorkerFactory,
  defaultWorker,
} from "./local-client.ts";
import { isLocalId } from "./local-process.ts";
import type { LocalStep } from "./local-protocol.ts";

const abortable = <T>(promise: Promise<T>, signal?: AbortSignal): Promise<T> =>
  !signal
    ? promise
    : new Promise<T>((resolve, reject) => {
        if (signal.aborted) return reject(new DOMException("aborted", "AbortError"));
        signal.addEventListener("abort", () => reject(new DOMException("aborted", "AbortError")), { once: true });
        promise.then(resolve, reject);
      });

/** The local volumes this page has open: one worker session each, the newest kept, older ones closed. */
export class LocalVolumes {
  private sessions = new Map<string, { session: Promise<LocalSession>; imageUrl: string | null }>();
  private volumes = new WeakMap<Volume, string>();
  constructor(
    private readonly createWorker: WorkerFactory = defaultWorker,
    /** Sessions kept open at once (each holds its volume in a worker). */
    private readonly keep = 2,
  ) {}

  /** A session the drop target just finished: it becomes the one its id opens. */
  adopt(session: LocalSession) {
    this.add(session.id, Promise.resolve(session));
  }

  private add(id: string, session: Promise<LocalSession>) {
    const old = this.sessions.get(id);
    if (old) this.close(id);
    this.sessions.set(id, { session, imageUrl: null });
    session.catch(() => this.sessions.get(id)?.session === session && this.sessions.delete(id));
    while (this.sessions.size > this.keep) this.close(this.sessions.keys().next().value!);
  }

  session(id: string): Promise<LocalSession> {
    const known = this.sessions.get(id);
    if (known) {
      // Most recently used last, so the oldest is closed first.
      this.sessions.delete(id);
      this.sessions.set(id, known);
      return known.session;
    }
    const session = loadLocalSession(id, this.createWorker).catch((err: unknown) => {
      if (err instanceof LocalVolumeError && err.notFound)
        throw new LocalVolumeError(
          null,
          `This volume is not in My volumes on this browser (it was opened on another browser or removed). Open the file again with "Open your own volume".`,
          true,
        );
      throw err;
    });
    this.add(id, session);
    return session;
  }

  /** The view with its similarity picture as a blob URL (made once per session). */
  async view(id: string): Promise<DatasetView> {
    const session = await this.session(id);
    const meta = session.meta;
    if (!meta) return buildingView(session.opened.view, session.progress);
    const entry = this.sessions.get(id);
    if (entry && !entry.imageUrl && typeof URL.createObjectURL === "function")
      entry.imageUrl = URL.createObjectURL(
        new Blob([meta.similarityPng as Uint8Array<ArrayBuffer>], { type: "image/png" }),
      );
    const view = meta.view;
    return {
      ...view,
      variables: view.variables.map((v) => ({ ...v, urls: { ...v.urls, similarityImage: entry?.imageUrl ?? "" } })),
    };
  }

  async volume(id: string): Promise<Volume> {
    const v = await (await this.session(id)).volume();
    this.volumes.set(v, id);
    return v;
  }

  /** Which local volume a Volume came from (marching cubes runs in its session's worker). */
  owner(volume: Volume): string | undefined {
    return this.volumes.get(volume);
  }

  close(id: string) {
    const entry = this.sessions.get(id);
    if (!entry) return;
    this.sessions.delete(id);
    if (entry.imageUrl) URL.revokeObjectURL(entry.imageUrl);
    void entry.session.then(
      (s) => s.dispose(),
      () => undefined,
    );
  }

  dispose() {
    for (const id of [...this.sessions.keys()]) this.close(id);
  }
}

const datasetOf = (url: string) => url.split("/")[0]!;

/** The pipeline's steps in the server build's stage names (store/load-state.ts stageLabel says them in words). */
const STAGE_OF: Record<LocalStep, string> = {
  read: "load",
  parse: "load",
  stats: "stats",
  similarity: "similarity",
  meshes: "meshes",
  save: "write",
};

/** A view still building, with the pipeline's last progress in its build state. */
export function buildingView(view: DatasetView, progress: { step: LocalStep; fraction: number } | null): DatasetView {
  if (!progress) return view;
  const build = { state: "building" as const, stage: STAGE_OF[progress.step], fraction: progress.fraction };
  return { ...view, variables: view.variables.map((v) => ({ ...v, build })) };
}

/** The similarity map once the session's pipeline has it, reporting its progress meanwhile. */
async function similarityOf(session: LocalSession, onWait: (w: BuildWait) => void, signal?: AbortSignal) {
  if (session.meta) return session.meta.similarity;
  const report = (p: { step: LocalStep; fraction: number }) =>
    onWait({
      state: "building",
      stage: STAGE_OF[p.step],
      fraction: p.fraction,
      message: "Being prepared in this browser.",
    });
  if (session.progress) report(session.progress);
  const stop = session.watch(report);
  try {
    return (await abortable(session.built, signal)).similarity;
  } catch (err) {
    if (!signal?.aborted && err instanceof DOMException && err.name === "AbortError")
      throw new LocalVolumeError(
        null,
        "the similarity map and representatives were not built (Cancel). Open the file again to build them.",
      );
    throw err;
  } finally {
    stop();
  }
}

export function localRenderParams(view: DatasetView): RenderParams {
  return renderParamsFromDefaults({ id: view.id }, view.variables[0]!.defaults);
}

/** Deps for local ids only (the catalogue is the server's). */
export function localDatasetDeps(local: LocalVolumes): Omit<DatasetDeps, "fetchCatalogue"> {
  return {
    fetchDataset: (id, signal) => abortable(local.view(id), signal),
    fetchRenderParams: async (variable, signal) =>
      localRenderParams(await abortable(local.view(datasetOf(variable.urls.volume)), signal)),
    fetchVolume: async (variable, onProgress, signal) => {
      onProgress({ received: 0, total: variable.fileBytes });
      const v = await abortable(local.volume(datasetOf(variable.urls.volume)), signal);
      onProgress({ received: variable.fileBytes, total: variable.fileBytes });
      return v;
    },
    fetchStats: async (variable, _onWait, signal) =>
      (await abortable(local.session(datasetOf(variable.urls.stats)), signal)).opened.stats,
    fetchSimilarity: async (variable, onWait, signal) =>
      similarityOf(await abortable(local.session(datasetOf(variable.urls.similarity)), signal), onWait, signal),
    fetchMesh: async (rep, onProgress, signal) => {
      const index = Number(rep.url.split("/").pop());
      const mesh = await abortable((await local.session(datasetOf(rep.url))).mesh(index), signal);
      onProgress({ received: rep.bytes, total: rep.bytes });
      return mesh;
    },
    extractMesh: async (volume, isovalue) => (await local.session(local.owner(volume)!)).extract(isovalue),
    dispose: () => local.dispose(),
  };
}

/** Local ids to the local deps, everything else to `remote` (httpDatasetDeps). */
export function routingDatasetDeps(remote: DatasetDeps, local: LocalVolumes): DatasetDeps {
  const l = localDatasetDeps(local);
  const byUrl = (url: string) => (isLocalId(url) ? l : remote);
  return {
    fetchCatalogue: (signal) => remote.fetchCatalogue(signal),
    fetchDataset: (id, signal) => (isLocalId(id) ? l : remote).fetchDataset(id, signal),
    fetchRenderParams: (variable, signal) => byUrl(variable.urls.volume).fetchRenderParams(variable, signal),
    fetchVolume: (variable, onProgress, signal) =>
      byUrl(variable.urls.volume).fetchVolume(variable, onProgress, signal),
    fetchStats: (variable, onWait, signal) => byUrl(variable.urls.stats).fetchStats(variable, onWait, signal),
    fetchSimilarity: (variable, onWait, signal) =>
      byUrl(variable.urls.similarity).fetchSimilarity(variable, onWait, signal),
    fetchMesh: (rep, onProgress, signal, level) => byUrl(rep.url).fetchMesh(rep, onProgress, signal, level),
    extractMesh: (volume, isovalue) => (local.owner(volume) ? l : remote).extractMesh(volume, isovalue),
    dispose: () => {
      l.dispose();
      remote.dispose();
    },
  };
}
