import type { DatasetRepresentative } from "@volumevisual/quiz-schema";
import type { IsoMesh } from "@volumevisual/renderer";
import { describe, expect, it } from "vitest";
import { MeshCache } from "./mesh-cache.ts";
import { levelKey, loadRepresentativeMesh, type MeshLevel } from "./mesh-levels.ts";
import { prefetchNeighbours } from "./mesh-prefetch.ts";

const mesh = (triangles: number): IsoMesh => ({
  positions: new Float32Array(3),
  normals: new Float32Array(3),
  indices: new Uint32Array(3 * triangles),
});

const rep = (isovalue: number, coarse: boolean): DatasetRepresentative => ({
  isovalue,
  rank: 1,
  vertices: 10,
  triangles: 500_000,
  bytes: 1000,
  url: `/m/${isovalue}`,
  ...(coarse
    ? {
        coarse: {
          vertices: 5,
          triangles: 100_000,
          bytes: 100,
          meshBytes: 120,
          error: 0.2,
          url: `/m/${isovalue}/coarse`,
        },
      }
    : {}),
});

/** A fake fetchMesh: a coarse level has 1 triangle, a full mesh 2; every request is logged. */
function fakeDeps(failCoarse = false) {
  const asked: string[] = [];
  return {
    asked,
    fetchMesh: (r: DatasetRepresentative, _p: unknown, _s?: AbortSignal, level: MeshLevel = "full") => {
      asked.push(`${r.isovalue}:${level}`);
      if (level === "coarse" && failCoarse) return Promise.reject(new Error("404"));
      return Promise.resolve(mesh(level === "coarse" ? 1 : 2));
    },
  };
}

describe("a representative's mesh, coarse first", () => {
  it("shows the coarse level, then the full mesh, and keeps both", async () => {
    const deps = fakeDeps();
    const cache = new MeshCache();
    const shown: string[] = [];
    const show = (m: IsoMesh, level: MeshLevel) => (shown.push(`${level}:${m.indices.length / 3}`), true);
    await loadRepresentativeMesh(deps, cache, rep(5, true), "k5", show, () => undefined);
    expect(shown).toEqual(["coarse:1", "full:2"]);
    expect(deps.asked).toEqual(["5:coarse", "5:full"]);
    expect(cache.has(levelKey("k5", "coarse"))).toBe(true);
    expect(cache.has("k5")).toBe(true);
    // Again: the full mesh from the cache, nothing fetched, no coarse detour.
    shown.length = 0;
    await loadRepresentativeMesh(deps, cache, rep(5, true), "k5", show, () => undefined);
    expect(shown).toEqual(["full:2"]);
    expect(deps.asked).toHaveLength(2);
  });

  it("skips a coarse level that fails or is absent, and stops when the mesh is no longer wanted", async () => {
    const shown: MeshLevel[] = [];
    const show = (_m: IsoMesh, level: MeshLevel) => (shown.push(level), true);
    const failing = fakeDeps(true);
    await loadRepresentativeMesh(failing, new MeshCache(), rep(5, true), "k", show, () => undefined);
    expect(shown).toEqual(["full"]);
    const small = fakeDeps();
    await loadRepresentativeMesh(small, new MeshCache(), rep(5, false), "k", show, () => undefined);
    expect(small.asked).toEqual(["5:full"]);
    const stale = fakeDeps();
    await loadRepresentativeMesh(
      stale,
      new MeshCache(),
      rep(5, true),
      "k",
      () => false,
      () => undefined,
    );
    expect(stale.asked).toEqual(["5:coarse"]);
  });

  it("prefetches both neighbours' coarse levels before either full mesh", async () => {
    const deps = fakeDeps();
    const cache = new MeshCache();
    const reps = [rep(1, true), rep(2, true), rep(3, false), rep(4, true)];
    await prefetchNeighbours(deps, cache, reps, reps[1]!, (r) => `k${r.isovalue}`, new AbortController().signal);
    expect(deps.asked).toEqual(["1:coarse", "3:full", "1:full"]);
    // With a neighbour's full mesh already here, its coarse level is not fetched.
    const warm = fakeDeps();
    const warmCache = new MeshCache();
    warmCache.set("k1", { mesh: mesh(2), source: "prebuilt" });
    await prefetchNeighbours(warm, warmCache, reps, reps[1]!, (r) => `k${r.isovalue}`, new AbortController().signal);
    expect(warm.asked).toEqual(["3:full"]);
  });
});
