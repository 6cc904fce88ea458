// The build pipeline on a catalogue made in code: outputs complete and consistent, up-to-date builds skipped,
// a changed volume refused until re-imported.
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { resolve } from "node:path";
import { gunzipSync } from "node:zlib";
import { decodeCompressedMesh, inlineRunner } from "@volumevisual/volume";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { loadCatalogue, type Catalogue } from "../catalogue.ts";
import { variableCacheDir } from "../paths.ts";
import { writeTestCatalogue } from "../testing/test-catalogue.ts";
import { buildTargets, selectTargets, UnknownDatasetError } from "./build-catalogue.ts";
import { DEFAULT_BUILD_OPTIONS } from "./record.ts";

let dir: string;
let catalogue: Catalogue;
beforeAll(async () => {
  dir = await mkdtemp(resolve(tmpdir(), "vv-datasets-"));
  const paths = { root: resolve(dir, "root"), cache: resolve(dir, "cache") };
  await writeTestCatalogue(paths);
  catalogue = await loadCatalogue(paths);
});
afterAll(() => rm(dir, { recursive: true, force: true }));

// A coarse budget under the blobs' larger meshes, so their coarse levels are built too.
const options = { ...DEFAULT_BUILD_OPTIONS, isovalues: 32, coarseTriangles: 400 };

describe("catalogue build", () => {
  it("builds statistics, the similarity map and a mesh per representative, then skips what is up to date", async () => {
    const targets = selectTargets(catalogue, []);
    expect(targets.map((t) => `${t.entry.id}/${t.variable.id}`)).toEqual(["blobs/value", "pair/ramp", "pair/waves"]);
    const progress: string[] = [];
    const first = await buildTargets(catalogue, targets, {
      runner: inlineRunner,
      options,
      onProgress: (_t, p) => progress.push(p.stage),
    });
    expect(first.map((o) => o.status)).toEqual(["built", "built", "built"]);
    expect(new Set(progress)).toEqual(new Set(["load", "stats", "similarity", "meshes", "write"]));

    const blobs = first[0]!.record!;
    const out = variableCacheDir(catalogue.paths, "blobs", "value");
    const read = async <T>(name: string) => JSON.parse(gunzipSync(await readFile(resolve(out, name))).toString()) as T;
    const stats = await read<{ histogram: { counts: number[] } }>("stats.json.gz");
    expect(stats.histogram.counts).toHaveLength(256);
    expect(stats.histogram.counts.reduce((a, b) => a + b, 0)).toBe(20 ** 3);
    const map = await read<{ isovalues: number[]; matrix: number[][]; representatives: number[] }>(
      "similarity.json.gz",
    );
    expect(map.matrix).toHaveLength(map.isovalues.length);
    expect(map.representatives.length).toBeGreaterThanOrEqual(4);
    expect(map.representatives.length).toBeLessThanOrEqual(10);
    expect(blobs.representatives.map((r) => Number(r.isovalue.toPrecision(7)))).toEqual(map.representatives);
    for (const [k, r] of blobs.representatives.entries()) {
      const bytes = gunzipSync(await readFile(resolve(out, `meshes/${k}.vvm2.gz`)));
      const mesh = await decodeCompressedMesh(bytes);
      expect(mesh.indices.length / 3).toBe(r.triangles);
      expect(mesh.positions.length / 3).toBe(r.vertices);
      expect(bytes.length).toBe(r.meshBytes);
      expect(mesh.isovalue).toBe(r.isovalue);
      if (r.coarse) {
        expect(r.coarse.file).toBe(`meshes/${k}.coarse.vvm2.gz`);
        const coarseBytes = gunzipSync(await readFile(resolve(out, r.coarse.file)));
        const coarse = await decodeCompressedMesh(coarseBytes);
        expect([coarse.triangles, coarse.vertices, coarseBytes.length]).toEqual([
          r.coarse.triangles,
          r.coarse.vertices,
          r.coarse.meshBytes,
        ]);
        expect(coarse.isovalue).toBe(r.isovalue);
      }
    }
    // Exactly the meshes over the budget have a coarse level, each of the budget's triangles.
    expect(blobs.representatives.map((r) => [r.triangles, r.coarse?.triangles ?? null])).toEqual([
      [948, 400],
      [684, 400],
      [464, 400],
      [224, null],
    ]);
    const png = await readFile(resolve(out, "similarity.png"));
    expect(png.subarray(1, 4).toString()).toBe("PNG");

    const second = await buildTargets(catalogue, targets, { runner: inlineRunner, options });
    expect(second.map((o) => o.status)).toEqual(["up to date", "up to date", "up to date"]);
    const again = selectTargets(catalogue, ["pair/waves"]);
    const forced = await buildTargets(catalogue, again, { runner: inlineRunner, options, force: true });
    expect(forced.map((o) => o.status)).toEqual(["built"]);
  });

  it("refuses a volume that changed since its entry was written", async () => {
    const target = selectTargets(catalogue, ["pair/ramp"]);
    const file = catalogue.fileOf(target[0]!.variable);
    const bytes = await readFile(file);
    const changed = Buffer.from(bytes);
    changed[changed.length - 1]! ^= 1;
    await writeFile(file, changed);
    try {
      const [outcome] = await buildTargets(catalogue, target, { runner: inlineRunner, options, force: true });
      expect(outcome?.status).toBe("failed");
      expect(outcome?.error).toMatch(/differs from what catalogue\/pair.json records.*re-import/);
    } finally {
      await writeFile(file, bytes);
    }
  });

  it("names unknown data sets and variables", () => {
    expect(() => selectTargets(catalogue, ["nope"])).toThrow(UnknownDatasetError);
    expect(() => selectTargets(catalogue, ["pair/nope"])).toThrow(/has no variable "nope" \(it has ramp, waves\)/);
  });
});
