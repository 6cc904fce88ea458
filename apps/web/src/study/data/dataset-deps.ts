// How the dataset slice reaches the server and the isosurface worker: one interface, so the slice's ordering and
// cancellation rules are tested without a server (store/dataset-slice.test.ts) and run on the real thing here.
import {
  DatasetCatalogueSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetViewSchema,
  migrateRenderParams,
  type DatasetCatalogue,
  type DatasetSimilarity,
  type DatasetStats,
  type DatasetVariableView,
  type DatasetView,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { createIsosurfaceExtractor, type IsoMesh, type IsosurfaceExtractor } from "@volumevisual/renderer";
import { importVolume, type Volume } from "@volumevisual/volume";
import { errorOf } from "../../lib/http/http-error.ts";
import { takeEarlyCatalogue, takeEarlyVolume } from "./early-fetch.ts";
import { type BuildWait, type ByteProgress, fetchBuilt, fetchBytes, fetchJson } from "./http.ts";
import { markLoad } from "./load-marks.ts";
import { createMeshClient, type MeshClient } from "./mesh-client.ts";

export interface DatasetDeps {
  fetchCatalogue(signal?: AbortSignal): Promise<DatasetCatalogue>;
  fetchDataset(id: string, signal?: AbortSignal): Promise<DatasetView>;
  fetchRenderParams(variable: DatasetVariableView, signal?: AbortSignal): Promise<RenderParams>;
  fetchVolume(
    variable: DatasetVariableView,
    onProgress: (p: ByteProgress) => void,
    signal?: AbortSignal,
  ): Promise<Volume>;
  fetchStats(
    variable: DatasetVariableView,
    onWait: (w: BuildWait) => void,
    signal?: AbortSignal,
  ): Promise<DatasetStats>;
  fetchSimilarity(
    variable: DatasetVariableView,
    onWait: (w: BuildWait) => void,
    signal?: AbortSignal,
  ): Promise<DatasetSimilarity>;
  /** The representative's mesh, or its coarse level of detail (`rep.coarse`; data/mesh-levels.ts). */
  fetchMesh: MeshClient["fetchMesh"];
  /** Marching cubes on the client (a Web Worker); rejects with an AbortError when a newer request replaces it. */
  extractMesh(volume: Volume, isovalue: number): Promise<IsoMesh>;
  dispose(): void;
}

export function httpDatasetDeps(): DatasetDeps {
  let extractor: IsosurfaceExtractor | null = null;
  let extractorVolume: Volume | null = null;
  let meshClient: MeshClient | null = null;
  return {
    fetchCatalogue: async (signal) => {
      // Opening /study/<id> asked for it already, before this code loaded (data/early-fetch.ts).
      const early = takeEarlyCatalogue();
      let json: unknown;
      if (early) {
        const res = await early;
        if (!res.ok) throw await errorOf(res);
        json = await res.json();
      } else json = await fetchJson("/api/datasets", signal);
      const catalogue = DatasetCatalogueSchema.parse(json);
      markLoad("vv:study:catalogue", { early: early !== null });
      return catalogue;
    },
    fetchDataset: async (id, signal) =>
      DatasetViewSchema.parse(await fetchJson(`/api/datasets/${encodeURIComponent(id)}`, signal)),
    fetchRenderParams: async (variable, signal) =>
      migrateRenderParams(await fetchJson(variable.urls.renderParams, signal)),
    fetchVolume: async (variable, onProgress, signal) => {
      const early = await takeEarlyVolume(variable.urls.volume, onProgress, signal);
      const bytes =
        early ??
        (await fetchBytes(variable.urls.volume, {
          onProgress,
          expected: variable.fileBytes,
          ...(signal ? { signal } : {}),
        }));
      const where = { url: variable.urls.volume, early: early !== null };
      markLoad("vv:study:volume-bytes", where);
      const volume = await importVolume(bytes, variable.fileName);
      markLoad("vv:study:volume-decoded", where);
      return volume;
    },
    fetchStats: (variable, onWait, signal) =>
      fetchBuilt(variable.urls.stats, async (res) => DatasetStatsSchema.parse(await res.json()), {
        onWait,
        ...(signal ? { signal } : {}),
      }),
    fetchSimilarity: (variable, onWait, signal) =>
      fetchBuilt(variable.urls.similarity, async (res) => DatasetSimilaritySchema.parse(await res.json()), {
        onWait,
        ...(signal ? { signal } : {}),
      }),
    // Fetched and decoded in a worker (data/mesh-worker.ts): a large mesh never holds up the page.
    fetchMesh: (rep, onProgress, signal, level) =>
      (meshClient ??= createMeshClient()).fetchMesh(rep, onProgress, signal, level),
    extractMesh: async (volume, isovalue) => {
      extractor ??= createIsosurfaceExtractor();
      if (extractorVolume !== volume) {
        extractor.setVolume(volume);
        extractorVolume = volume;
      }
      const { positions, normals, indices } = await extractor.extract(isovalue);
      return { positions, normals, indices };
    },
    dispose: () => {
      extractor?.dispose();
      extractor = null;
      extractorVolume = null;
      meshClient?.dispose();
      meshClient = null;
    },
  };
}
