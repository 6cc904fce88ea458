// Builds one variable of one data set into the cache: statistics for the transfer-function editor, the isosurface similarity map (JSON and PNG) and a mesh per representative isovalue.
// Everything is written to a temporary folder and moved into place at the end, build.json last, so readers never
// see half a build.
import { createHash } from "node:crypto";
import { mkdir, readFile, rename, rm, writeFile } from "node:fs/promises";
import { dirname, resolve } from "node:path";
import { gzipSync } from "node:zlib";
import type { DatasetEntry, DatasetVariable } from "@volumevisual/quiz-schema";
import {
  computeSimilarityMap,
  encodeCompressedMesh,
  gradientStatistics,
  histogram,
  marchingCubes,
  moments,
  similarityMapPng,
  simplifyMesh,
  type SimilarityRunner,
  type Volume,
} from "@volumevisual/volume";
import { importVolumeFile } from "@volumevisual/volume/node";
import type { Catalogue } from "../catalogue.ts";
import { variableCacheDir } from "../paths.ts";
import {
  buildStamp,
  PIPELINE_VERSION,
  type BuildOptions,
  type BuildRecord,
  type BuiltFile,
  type Representative,
} from "./record.ts";

export type BuildStage = "load" | "stats" | "similarity" | "meshes" | "write";

export interface BuildProgress {
  stage: BuildStage;
  /** 0-1 within the stage. */
  fraction: number;
  detail?: string;
}

export interface BuildContext {
  catalogue: Catalogue;
  runner: SimilarityRunner;
  options: BuildOptions;
  onProgress?: (p: BuildProgress) => void;
}

export class BuildError extends Error {
  override name = "BuildError";
}

const sha256 = (bytes: Uint8Array) => createHash("sha256").update(bytes).digest("hex");
const round = (x: number, digits: number) => Number(x.toPrecision(digits));

export async function buildVariable(
  ctx: BuildContext,
  entry: DatasetEntry,
  variable: DatasetVariable,
): Promise<BuildRecord> {
  const progress = ctx.onProgress ?? (() => undefined);
  const started = performance.now();
  const seconds: Record<string, number> = {};
  const lap = (name: string, since: number) => {
    seconds[name] = round((performance.now() - since) / 1000, 3);
    return performance.now();
  };
  const sourcePath = ctx.catalogue.fileOf(variable);
  const sourceBytes = new Uint8Array(await readFile(sourcePath));
  const sourceSha = sha256(sourceBytes);
  if (sourceSha !== variable.fileSha256) {
    throw new BuildError(
      `volumes/${variable.file} differs from what catalogue/${entry.id}.json records (sha256); ` +
        `re-import it with \`npm run datasets -- import <file> --id ${entry.id}\``,
    );
  }
  const finalDir = variableCacheDir(ctx.catalogue.paths, entry.id, variable.id);
  const tmpDir = `${finalDir}.tmp-${process.pid}-${Date.now()}`;
  await rm(tmpDir, { recursive: true, force: true });
  await mkdir(resolve(tmpDir, "meshes"), { recursive: true });
  const files: Record<string, BuiltFile> = {};
  const put = async (name: string, bytes: Uint8Array, contentType: string, gzip: boolean) => {
    await writeFile(resolve(tmpDir, name), bytes);
    files[name] = { bytes: bytes.length, sha256: sha256(bytes), contentType, gzip };
  };
  const putJson = (name: string, value: unknown) =>
    put(`${name}.gz`, gzipSync(JSON.stringify(value), { level: 6 }), "application/json", true);

  try {
    let t = performance.now();
    progress({ stage: "load", fraction: 0, detail: variable.file });
    const volume: Volume = await importVolumeFile(sourcePath);
    if (volume.dims.join() !== entry.dims.join())
      throw new BuildError(
        `volumes/${variable.file} is ${volume.dims.join("x")}, the entry says ${entry.dims.join("x")}`,
      );
    t = lap("load", t);

    progress({ stage: "stats", fraction: 0 });
    await putJson("stats.json", {
      dataset: entry.id,
      variable: variable.id,
      dims: volume.dims,
      type: volume.type,
      spacing: volume.spacing,
      range: volume.range,
      ...moments(volume),
      histogram: histogram(volume, 256),
      gradient: gradientStatistics(volume, 128),
    });
    t = lap("stats", t);

    progress({ stage: "similarity", fraction: 0 });
    const map = await computeSimilarityMap(volume, {
      isovalues: ctx.options.isovalues,
      maxBlocks: ctx.options.maxBlocks,
      runner: ctx.runner,
      onProgress: (stage, done, total) =>
        progress({
          stage: "similarity",
          fraction: stage === "fields" ? (0.2 * done) / total : 0.2 + (0.8 * done) / total,
          detail: stage === "fields" ? "distance fields" : "joint histograms",
        }),
    });
    if (map.representatives.length === 0)
      throw new BuildError(`${entry.id}/${variable.id} has no isosurface at any sampled isovalue (is it constant?)`);
    await putJson("similarity.json", {
      dataset: entry.id,
      variable: variable.id,
      isovalues: map.isovalues.map((v) => round(v, 7)),
      matrix: map.matrix.map((row) => row.map((v) => round(v, 4))),
      representatives: map.representatives.map((v) => round(v, 7)),
      representativeIndices: map.representativeIndices,
      selectionOrder: map.selectionOrder,
      selectionPriority: map.selectionPriority.map((p) => round(p, 5)),
      grid: map.grid,
    });
    await put("similarity.png", await similarityMapPng(map), "image/png", false);
    t = lap("similarity", t);

    const representatives: Representative[] = [];
    for (const [k, index] of map.representativeIndices.entries()) {
      progress({
        stage: "meshes",
        fraction: k / map.representativeIndices.length,
        detail: `isovalue ${round(map.isovalues[index]!, 4)}`,
      });
      const isovalue = map.isovalues[index] as number;
      const mesh = marchingCubes(volume, isovalue);
      // VVM2 (meshoptimizer-compressed; volume mesh/compressed-mesh.ts) with gzip over it, served as it is stored.
      const name = `meshes/${k}.vvm2.gz`;
      const encoded = await encodeCompressedMesh(mesh, isovalue);
      await put(name, gzipSync(encoded, { level: 9 }), "application/vnd.volumevisual.mesh", true);
      // A coarse level of detail of a large mesh (volume mesh/coarse-mesh.ts), shown while the full one streams in.
      const coarse = await simplifyMesh(mesh, ctx.options.coarseTriangles);
      let coarseRecord: Representative["coarse"];
      if (coarse) {
        const coarseName = `meshes/${k}.coarse.vvm2.gz`;
        const coarseEncoded = await encodeCompressedMesh(coarse.mesh, isovalue);
        await put(coarseName, gzipSync(coarseEncoded, { level: 9 }), "application/vnd.volumevisual.mesh", true);
        coarseRecord = {
          vertices: new DataView(coarseEncoded.buffer).getUint32(4, true),
          triangles: coarse.mesh.indices.length / 3,
          meshBytes: coarseEncoded.length,
          error: round(coarse.error, 4),
          file: coarseName,
        };
      }
      representatives.push({
        isovalue,
        rank: map.selectionOrder.indexOf(index) + 1,
        vertices: encoded.length > 0 ? new DataView(encoded.buffer).getUint32(4, true) : 0,
        triangles: mesh.indices.length / 3,
        meshBytes: encoded.length,
        file: name,
        ...(coarseRecord ? { coarse: coarseRecord } : {}),
      });
    }
    lap("meshes", t);

    progress({ stage: "write", fraction: 0 });
    seconds["total"] = round((performance.now() - started) / 1000, 3);
    const record: BuildRecord = {
      pipeline: PIPELINE_VERSION,
      stamp: buildStamp(sourceSha, ctx.options),
      dataset: entry.id,
      variable: variable.id,
      source: { file: variable.file, sha256: sourceSha },
      options: ctx.options,
      builtAt: new Date().toISOString(),
      seconds,
      volume: { dims: [...volume.dims], type: volume.type, spacing: [...volume.spacing], range: [...volume.range] },
      similarity: { isovalues: map.isovalues.length, grid: map.grid.dims, blockSize: map.grid.blockSize },
      representatives,
      files,
    };
    await writeFile(resolve(tmpDir, "build.json"), JSON.stringify(record, null, 1));
    await mkdir(dirname(finalDir), { recursive: true });
    const oldDir = `${finalDir}.old-${process.pid}-${Date.now()}`;
    await rename(finalDir, oldDir).catch(() => undefined);
    await rename(tmpDir, finalDir);
    await rm(oldDir, { recursive: true, force: true });
    return record;
  } catch (err) {
    await rm(tmpDir, { recursive: true, force: true });
    throw err;
  }
}
