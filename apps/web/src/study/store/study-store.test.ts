import {
  defaultRenderParams,
  type DatasetRepresentative,
  type DatasetVariableView,
  type DatasetView,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import type { IsoMesh } from "@volumevisual/renderer";
import { createVolume, type Volume } from "@volumevisual/volume";
import { describe, expect, it } from "vitest";
import type { DatasetDeps } from "../data/dataset-deps.ts";
import { isSettled } from "./load-state.ts";
import { createStudyStore } from "./study-store.ts";

interface Deferred<T> {
  promise: Promise<T>;
  resolve: (v: T) => void;
  reject: (e: unknown) => void;
}
function deferred<T>(): Deferred<T> {
  let resolve!: (v: T) => void;
  let reject!: (e: unknown) => void;
  const promise = new Promise<T>((res, rej) => {
    resolve = res;
    reject = rej;
  });
  return { promise, resolve, reject };
}
const tick = () => new Promise((r) => setTimeout(r, 0));

function variable(id: string, reps: DatasetRepresentative[]): DatasetVariableView {
  const params = defaultRenderParams({ dataset: { id }, valueRange: [0, 255] });
  return {
    id: "value",
    name: "Value",
    unit: "",
    type: "uint8",
    range: [0, 255],
    fileBytes: 100,
    fileName: `${id}.nrrd`,
    defaults: {
      transferFunction: params.transferFunction,
      view: params.view,
      samplingRate: 1,
      lighting: params.lighting,
      isovalue: reps[0]?.isovalue ?? 100,
      background: "#ffffff",
    },
    urls: { volume: `${id}/v`, renderParams: `${id}/p`, stats: `${id}/s`, similarity: `${id}/m`, similarityImage: "" },
    build: { state: "built", builtAt: "", isovalues: 128, representatives: reps },
  };
}
const rep = (isovalue: number, bytes = 1000): DatasetRepresentative => ({
  isovalue,
  rank: 1,
  vertices: 3,
  triangles: 1,
  bytes,
  url: `mesh/${isovalue}`,
});
function dataset(id: string, reps: DatasetRepresentative[]): DatasetView {
  return {
    id,
    title: id,
    domain: "scientific",
    set: "study",
    dims: [2, 2, 2],
    spacing: [1, 1, 1],
    spacingUnit: "voxel",
    description: "",
    defaultVariable: "value",
    credit: { acknowledgement: "a", license: "l", source: "s" },
    paper: null,
    notes: [],
    defaults: variable(id, reps).defaults,
    url: `/api/datasets/${id}`,
    variables: [variable(id, reps)],
  };
}
const volumeOf = (fill: number): Volume =>
  createVolume({
    dims: [2, 2, 2],
    spacing: [1, 1, 1],
    origin: [0, 0, 0],
    type: "uint8",
    data: new Uint8Array(8).fill(fill),
  });
const meshOf = (n: number): IsoMesh => ({
  positions: new Float32Array(9),
  normals: new Float32Array(9),
  indices: new Uint32Array(n),
});

/** Deps whose answers the test hands out by URL, in any order. */
function controlledDeps(datasets: DatasetView[]) {
  const pending = new Map<string, Deferred<unknown>>();
  const calls: string[] = [];
  const wait = <T>(key: string) => {
    calls.push(key);
    let d = pending.get(key);
    if (!d) pending.set(key, (d = deferred()));
    return d.promise as Promise<T>;
  };
  const answer = (key: string, value: unknown) => {
    let d = pending.get(key);
    if (!d) pending.set(key, (d = deferred()));
    d.resolve(value);
  };
  const deps: DatasetDeps = {
    fetchCatalogue: () => Promise.resolve({ version: 1, datasets }),
    fetchDataset: (id) => Promise.resolve(datasets.find((d) => d.id === id)!),
    fetchRenderParams: (v) => wait(v.urls.renderParams),
    fetchVolume: (v) => wait(v.urls.volume),
    fetchStats: (v) => wait(v.urls.stats),
    fetchSimilarity: (v) => wait(v.urls.similarity),
    fetchMesh: (r, _progress, _signal, level) => wait(level === "coarse" && r.coarse ? r.coarse.url : r.url),
    extractMesh: (_v, iso) => wait(`worker/${iso}`),
    dispose: () => undefined,
  };
  return { deps, answer, calls };
}
const paramsFor = (id: string, isovalue: number): RenderParams => ({
  ...defaultRenderParams({ dataset: { id }, valueRange: [0, 255] }),
  isovalue,
});
const stats = { range: [0, 255], mean: 1, std: 1, histogram: { min: 0, max: 255, counts: [1] } };
const similarity = { isovalues: [10, 20], representatives: [10, 20], representativeIndices: [0, 1] };

describe("study store: opening data sets", () => {
  it("never shows a stale volume: switching mid-load drops the old data set's late answers", async () => {
    const a = dataset("a", [rep(10)]);
    const b = dataset("b", [rep(20)]);
    const { deps, answer } = controlledDeps([a, b]);
    const store = createStudyStore({ deps });
    void store.getState().openDataset({ id: "a" });
    await tick();
    answer("a/p", paramsFor("a", 10));
    await tick();
    expect(store.getState().params?.dataset.id).toBe("a");

    void store.getState().openDataset({ id: "b" });
    // At once: nothing of "a" is left on screen.
    expect(store.getState()).toMatchObject({ volume: null, mesh: null, params: null, dataset: null });
    await tick();
    answer("a/v", volumeOf(1));
    answer("mesh/10", meshOf(3));
    answer("a/s", stats);
    answer("a/m", similarity);
    await tick();
    expect(store.getState().volume).toBeNull();
    expect(store.getState().stats).toBeNull();
    expect(store.getState().dataset?.id).toBe("b");

    answer("b/p", paramsFor("b", 20));
    const vb = volumeOf(2);
    answer("b/v", vb);
    answer("mesh/20", meshOf(6));
    answer("b/s", stats);
    answer("b/m", similarity);
    await tick();
    await tick();
    const s = store.getState();
    expect(s.volume).toBe(vb);
    expect(s.mesh?.indices.length).toBe(6);
    expect(s.load.mesh).toMatchObject({ status: "ready", isovalue: 20, source: "prebuilt" });
    expect(isSettled(s.load, s.params!.isovalue)).toBe(true);
  });

  it("takes the prebuilt mesh of any representative at once, its neighbour next, and marching cubes between", async () => {
    const a = dataset("a", [rep(10), rep(30, 50 * 1024 * 1024)]);
    const { deps, answer, calls } = controlledDeps([a]);
    const store = createStudyStore({ deps });
    void store
      .getState()
      .openDataset({ id: "a" }, (d) => ({ params: { ...d, isovalue: 30 }, viewMode: "side-by-side" }));
    await tick();
    answer("a/p", paramsFor("a", 10));
    await tick();
    // A large representative is fetched too, without waiting for the volume.
    expect(calls.filter((c) => c.startsWith("mesh/"))).toEqual(["mesh/30"]);
    answer("mesh/30", meshOf(9));
    await tick();
    expect(store.getState().load.mesh).toMatchObject({ status: "ready", isovalue: 30, source: "prebuilt" });
    // Its neighbour on the isovalue axis is fetched next, into the cache.
    expect(calls.filter((c) => c.startsWith("mesh/"))).toEqual(["mesh/30", "mesh/10"]);
    answer("mesh/10", meshOf(3));
    await tick();
    const before = calls.length;
    store.getState().setIsovalue(10);
    await tick();
    expect(calls.length).toBe(before);
    expect(store.getState().load.mesh).toMatchObject({ status: "ready", isovalue: 10, source: "prebuilt" });
    expect(store.getState().mesh?.indices.length).toBe(3);

    // Between representatives: marching cubes, once the volume is in.
    store.getState().setIsovalue(20);
    await tick();
    expect(calls).not.toContain("worker/20");
    expect(store.getState().load.mesh.status).toBe("loading");
    answer("a/v", volumeOf(1));
    await tick();
    expect(calls).toContain("worker/20");
    answer("worker/20", meshOf(6));
    await tick();
    expect(store.getState().load.mesh).toMatchObject({ status: "ready", isovalue: 20, source: "worker" });
    expect(store.getState().mesh?.indices.length).toBe(6);
  });

  it("reports an unknown data set and an unknown variable in words", async () => {
    const a = dataset("a", [rep(10)]);
    const { deps } = controlledDeps([a]);
    const store = createStudyStore({ deps });
    await store.getState().openDataset({ id: "nope" });
    expect(store.getState().load.error).toBe('There is no data set "nope".');
    void store.getState().openDataset({ id: "a", variable: "salt" });
    await tick();
    expect(store.getState().load.notices[0]).toMatch(/has no variable "salt"; showing Value/);
  });
});

describe("study store: editing", () => {
  async function opened() {
    const a = dataset("a", [rep(10)]);
    const { deps, answer } = controlledDeps([a]);
    const store = createStudyStore({ deps });
    void store.getState().openDataset({ id: "a" });
    await tick();
    answer("a/p", paramsFor("a", 10));
    await tick();
    return store;
  }

  it("records the control that changed for the pipeline strip", async () => {
    const store = await opened();
    store.getState().setCutting("y", "max", 0.5);
    expect(store.getState().params!.cutting.y).toEqual([0, 0.5]);
    expect(store.getState().lastControl).toBe("cutting");
    store.getState().setLighting({ enabled: false });
    expect(store.getState().lastControl).toBe("lighting-enabled");
    store.getState().setSamplingRate(3);
    expect(store.getState().lastControl).toBe("sampling-rate");
  });

  it("keeps the transfer function's undo history and applies the picker to the selection", async () => {
    const store = await opened();
    const tf = store.getState().params!.transferFunction;
    store.getState().setTfSelection({ kind: "color", index: 0 });
    store.getState().applyColor("#00ff00", { label: "Change color" });
    expect(store.getState().params!.transferFunction.colorNodes[0]!.color).toBe("#00ff00");
    expect(store.getState().tfHistory!.present).toBe(store.getState().params!.transferFunction);
    store.getState().undoTransferFunction();
    expect(store.getState().params!.transferFunction).toEqual(tf);
    store.getState().redoTransferFunction();
    expect(store.getState().params!.transferFunction.colorNodes[0]!.color).toBe("#00ff00");
  });

  it("Reset All restores the defaults and can itself be undone", async () => {
    const store = await opened();
    const defaults = store.getState().defaults!;
    store.getState().setCutting("x", "min", 0.3);
    store.getState().setViewMode("superimposed");
    store
      .getState()
      .editTransferFunction(
        { ...defaults.transferFunction, opacityNodes: [{ value: 0, opacity: 0.5 }] },
        { label: "Move opacity point" },
      );
    const changed = store.getState().params;
    store.getState().resetAll();
    expect(store.getState().params).toEqual(defaults);
    expect(store.getState().viewMode).toBe("side-by-side");
    store.getState().undoReset();
    expect(store.getState().params).toEqual(changed);
    expect(store.getState().viewMode).toBe("superimposed");
    expect(store.getState().beforeReset).toBeNull();
  });
});

describe("study store: a large mesh's coarse level first", () => {
  it("shows the coarse level while the full mesh loads, and is settled only with the full one", async () => {
    const large: DatasetRepresentative = {
      ...rep(10),
      coarse: { vertices: 3, triangles: 1, bytes: 10, meshBytes: 12, error: 0.5, url: "mesh/10/coarse" },
    };
    const a = dataset("a", [large, rep(20)]);
    const { deps, answer, calls } = controlledDeps([a]);
    const store = createStudyStore({ deps });
    void store.getState().openDataset({ id: "a" });
    await tick();
    answer("a/p", paramsFor("a", 10));
    answer("a/v", volumeOf(1));
    answer("a/s", stats);
    answer("a/m", similarity);
    await tick();
    expect(calls.filter((c) => c.startsWith("mesh/"))).toEqual(["mesh/10/coarse"]);
    answer("mesh/10/coarse", meshOf(3));
    await tick();
    let s = store.getState();
    expect(s.mesh?.indices.length).toBe(3);
    expect(s.load.mesh).toMatchObject({ status: "loading", isovalue: 10, level: "coarse" });
    expect(isSettled(s.load, 10)).toBe(false);
    // The full mesh is asked for right after the coarse one, and nothing else until it is in.
    expect(calls.filter((c) => c.startsWith("mesh/"))).toEqual(["mesh/10/coarse", "mesh/10"]);
    answer("mesh/10", meshOf(30));
    await tick();
    s = store.getState();
    expect(s.mesh?.indices.length).toBe(30);
    expect(s.load.mesh).toMatchObject({ status: "ready", isovalue: 10, level: "full" });
    expect(isSettled(s.load, 10)).toBe(true);
  });
});
