// How the dataset slice reaches the server and the isosurface worker: one interface, so the slice's ordering and
// cancellation rules are tested without a server (store/dataset-slice.test.ts) and run on the real thing here.
import {
  DatasetCatalogueSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetViewSchema,
  migrateRenderParams,
  type DatasetCatalogue,
  type DatasetRepresentative,
  type DatasetSimilarity,
  type DatasetStats,
  type DatasetVariableView,
  type DatasetView,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { createIsosurfaceExtractor, type IsoMesh, type IsosurfaceExtractor } from "@volumevisual/renderer";
import { importVolume, type Volume } from "@volumevisual/volume";
import { type BuildWait, type ByteProgress, fetchBuilt, fetchBytes, fetchJson } from "./http.ts";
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
  fetchMesh(rep: DatasetRepresentative, onProgress: (p: ByteProgress) => void, signal?: AbortSignal): Promise<IsoMesh>;
  /** Marching cubes on the client (a Web Worker); rejects with an AbortError when a newer request replaces it. */
  extractMesh(volume: Volume, isovalue: number): Promise<IsoMesh>;
  dispose(): void;
}

export function httpDatasetDeps(): DatasetDeps {
  let extractor: IsosurfaceExtractor | null = null;
  let extractorVolume: Volume | null = null;
  let meshClient: MeshClient | null = null;
  return {
    fetchCatalogue: async (signal) => DatasetCatalogueSchema.parse(await fetchJson("/api/datasets", signal)),
    fetchDataset: async (id, signal) =>
      DatasetViewSchema.parse(await fetchJson(`/api/datasets/${encodeURIComponent(id)}`, signal)),
    fetchRenderParams: async (variable, signal) =>
      migrateRenderParams(await fetchJson(variable.urls.renderParams, signal)),
    fetchVolume: async (variable, onProgress, signal) => {
      const bytes = await fetchBytes(variable.urls.volume, {
        onProgress,
        expected: variable.fileBytes,
        ...(signal ? { signal } : {}),
      });
      return importVolume(bytes, variable.fileName);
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
    fetchMesh: (rep, onProgress, signal) => (meshClient ??= createMeshClient()).fetchMesh(rep, onProgress, signal),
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
