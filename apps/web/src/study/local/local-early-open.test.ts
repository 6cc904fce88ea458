// Opening early: the panel store, the pipeline client and the local deps driven through a scripted worker that
// answers as local-worker.ts does ("opened" with a volume copy, then progress, then "ready" or a stopped build), so
// the order is checked without a browser: the volume is on screen before the similarity map, its statistics are
// there at once, the similarity map waits for the pipeline, and Cancel then stops only the build.
import type { DatasetSimilarity, DatasetStats } from "@volumevisual/quiz-schema";
import { describe, expect, it, vi } from "vitest";
import type { LocalMeta } from "./local-db.ts";
import { buildingView, localDatasetDeps, LocalVolumes } from "./local-deps.ts";
import { localDatasetView } from "./local-process.ts";
import type { LocalRequest, LocalResponse, TransferredVolume } from "./local-protocol.ts";
import { BUILD_STOPPED_NOTICE, createLocalPanelStore } from "./local-store.ts";
import { similarityWorkerCount } from "./similarity-runner.ts";

const ID = "local:00112233445566aa";

/** A worker whose answers the test sends (`reply`), recording what it was asked and whether it was terminated. */
function scriptedWorker() {
  const requests: LocalRequest[] = [];
  const worker = {
    onmessage: null as ((e: MessageEvent<LocalResponse>) => void) | null,
    onerror: null,
    terminated: false,
    terminate() {
      this.terminated = true;
    },
    postMessage(request: LocalRequest) {
      requests.push(request);
    },
  };
  const reply = (data: LocalResponse) => worker.onmessage?.({ data } as MessageEvent<LocalResponse>);
  return { worker, requests, reply, asWorker: worker as unknown as Worker };
}

const stats = { dataset: ID, histogram: { counts: [5, 3, 2, 1] } } as unknown as DatasetStats;
const similarity = {
  dataset: ID,
  isovalues: [10, 25, 30],
  selectionOrder: [1, 0],
  representatives: [10, 25],
  representativeIndices: [0, 1],
} as unknown as DatasetSimilarity;
const view = (built: boolean) =>
  localDatasetView({
    id: ID,
    name: "scan.nrrd",
    volume: { dims: [4, 4, 4], spacing: [1, 1, 1], type: "uint8", range: [0, 40] },
    fileBytes: 64,
    stats,
    similarity: built ? similarity : null,
    representatives: built ? [] : null,
    notes: [],
  });

const transferred = (): TransferredVolume => ({
  dims: [4, 4, 4],
  spacing: [1, 1, 1],
  origin: [0, 0, 0],
  type: "uint8",
  range: [0, 40],
  data: new Uint8Array(64).fill(7),
});

const opened = (): LocalResponse => ({
  type: "opened",
  opened: { id: ID, name: "scan.nrrd", view: view(false), stats },
  volume: transferred(),
});

const meta = (): LocalMeta => ({
  id: ID,
  name: "scan.nrrd",
  dims: [4, 4, 4],
  type: "uint8",
  bytesOnDisk: 64,
  savedAt: "2026-01-01T00:00:00.000Z",
  view: view(true),
  stats,
  similarity,
  similarityPng: new Uint8Array(1),
});

function setup() {
  const w = scriptedWorker();
  const volumes = new LocalVolumes(() => {
    throw new Error("nothing is loaded from My volumes here");
  });
  const onReady = vi.fn();
  const store = createLocalPanelStore({ volumes, onReady, createWorker: () => w.asWorker });
  // The list reads IndexedDB, which a unit test has none of.
  store.setState({ refreshList: vi.fn(() => Promise.resolve()) });
  store.getState().open([new File([new Uint8Array(64)], "scan.nrrd")]);
  return { ...w, volumes, onReady, store, deps: localDatasetDeps(volumes) };
}

const variable = (v = view(false).variables[0]!) => v;
const tick = () => new Promise((r) => setTimeout(r, 0));

describe("a dropped volume opens before its similarity map", () => {
  it("navigates on 'opened' with the job still running; stats at once, the similarity map when 'ready'", async () => {
    const { reply, requests, worker, onReady, store, deps, volumes } = setup();
    reply({ type: "progress", step: "stats", fraction: 1 });
    reply(opened());
    reply({ type: "progress", step: "similarity", fraction: 0 });
    await tick();
    await tick();
    expect(onReady.mock.calls).toEqual([[ID]]);
    expect(store.getState().job?.opened).toBe(true);
    expect(worker.terminated).toBe(false);

    // The study store's questions, answered while the worker is still building.
    const shown = await volumes.view(ID);
    expect(shown.variables[0]!.build).toEqual({ state: "building", stage: "similarity", fraction: 0 });
    expect(await deps.fetchStats(variable(), () => undefined)).toBe(stats);
    const volume = await deps.fetchVolume(variable(), () => undefined);
    expect([volume.dims, volume.data.length, volume.data[0]]).toEqual([[4, 4, 4], 64, 7]);
    expect(requests.map((r) => r.type)).toEqual(["open"]);
    // The first frame lets the build take every core.
    (await volumes.session(ID)).shown();
    expect(requests.map((r) => r.type)).toEqual(["open", "shown"]);

    const waits: (string | null)[] = [];
    let answered: DatasetSimilarity | null = null;
    const pending = deps
      .fetchSimilarity(variable(), (w) => waits.push(`${w.stage} ${w.fraction}`))
      .then((s) => (answered = s));
    await tick();
    reply({ type: "progress", step: "similarity", fraction: 0.5, detail: "joint histograms" });
    await tick();
    expect(answered).toBeNull();
    expect(store.getState().job?.steps.similarity).toEqual({
      status: "running",
      fraction: 0.5,
      detail: "joint histograms",
    });
    expect((await volumes.view(ID)).variables[0]!.build).toEqual({
      state: "building",
      stage: "similarity",
      fraction: 0.5,
    });
    reply({ type: "progress", step: "meshes", fraction: 0 });
    reply({ type: "ready", meta: meta() });
    await pending;
    expect(answered).toBe(similarity);
    expect(waits).toEqual(["similarity 0", "similarity 0.5", "meshes 0"]);
    await tick();
    expect(store.getState().job).toBeNull();
    expect(store.getState().notice).toBeNull();
    expect((await volumes.view(ID)).variables[0]!.build.state).toBe("built");
    expect(store.getState().refreshList).toHaveBeenCalledTimes(1);
  });

  it("Cancel after opening stops only the build: the worker keeps serving the volume", async () => {
    const { reply, requests, worker, store, deps, volumes } = setup();
    reply(opened());
    await tick();
    await tick();
    const waiting = deps.fetchSimilarity(variable(), () => undefined);
    store.getState().cancel();
    expect(requests.map((r) => r.type)).toEqual(["open", "cancel"]);
    expect(worker.terminated).toBe(false);
    expect(store.getState().job).toBeNull();
    expect(store.getState().notice).toBe(BUILD_STOPPED_NOTICE);
    // What the worker says when it has stopped.
    reply({ type: "error", code: null, message: "cancelled", build: { cancelled: true } });
    await expect(waiting).rejects.toThrow(
      "the similarity map and representatives were not built (Cancel). Open the file again to build them.",
    );
    expect((await deps.fetchVolume(variable(), () => undefined)).data.length).toBe(64);
    // Later volume copies come from the worker, which still answers.
    const again = (await volumes.session(ID)).volume();
    expect(requests.at(-1)).toEqual({ type: "volume" });
    reply({ type: "volume", volume: transferred() });
    expect((await again).dims).toEqual([4, 4, 4]);
  });

  it("a build that fails after opening says why beside the pickers; the volume stays open", async () => {
    const { reply, store, worker } = setup();
    reply(opened());
    await tick();
    reply({ type: "error", code: null, message: "out of memory", build: { cancelled: false } });
    await tick();
    expect(store.getState().job).toBeNull();
    expect(store.getState().error).toEqual({ file: "scan.nrrd", code: null, message: "out of memory" });
    expect(worker.terminated).toBe(false);
  });

  it("Cancel before opening terminates the worker, and nothing opens", async () => {
    const { reply, worker, store, onReady } = setup();
    reply({ type: "progress", step: "parse", fraction: 0.5 });
    store.getState().cancel();
    expect(worker.terminated).toBe(true);
    expect(store.getState().notice).toBeNull();
    reply(opened());
    await tick();
    await tick();
    expect(onReady).not.toHaveBeenCalled();
  });
});

describe("the pieces", () => {
  it("a building view carries the pipeline's step as the server's stage names", () => {
    const v = view(false);
    expect(v.variables[0]!.build).toEqual({ state: "building", stage: "similarity", fraction: 0 });
    expect(buildingView(v, { step: "save", fraction: 0.25 }).variables[0]!.build).toEqual({
      state: "building",
      stage: "write",
      fraction: 0.25,
    });
    expect(buildingView(v, null)).toBe(v);
    // The placeholder isovalue before the map: the middle of the range; then the most representative one.
    expect(v.defaults.isovalue).toBe(20);
    expect(view(true).defaults.isovalue).toBe(25);
  });

  it("the similarity pool takes every core up to four", () => {
    expect([1, 2, 3, 8, 0, undefined].map(similarityWorkerCount)).toEqual([1, 2, 3, 4, 2, 2]);
  });
});
