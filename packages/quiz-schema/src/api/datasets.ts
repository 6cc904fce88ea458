// What the data set routes answer (apps/api/src/routes/datasets.ts): the catalogue's entries as the manifest has
// them, with per variable the URLs of its files and the state of its build, and the JSON files the build writes
// (datasets/src/build/pipeline.ts). The API serializes its replies through these schemas and the web app parses them
// with the same ones.
import { z } from "zod";
import {
  DatasetDefaultsSchema,
  DatasetEntryFieldsSchema,
  DatasetIdSchema,
  VoxelTypeSchema,
} from "../dataset-manifest.ts";

const vec3 = z.tuple([z.number(), z.number(), z.number()]);

/** One representative isosurface of a built variable, with the URL of its mesh (VVM2, volume mesh/compressed-mesh.ts). */
export const DatasetRepresentativeSchema = z.object({
  isovalue: z.number(),
  /** Its place in the greedy selection, 0 the most representative. */
  rank: z.number().int(),
  vertices: z.number().int(),
  triangles: z.number().int(),
  /** Transfer size (gzip); a client may prefer marching cubes on the volume it has for very large meshes. */
  bytes: z.number().int(),
  /** The VVM2 mesh's size once the transfer's gzip is undone (a progress bar's total); absent when unknown. */
  meshBytes: z.number().int().optional(),
  url: z.string(),
  /**
   * A simplified level of detail of a large mesh (VVM2 too), to show while the full one arrives; absent when the
   * mesh is small enough to be its own first level. `error`: the simplifier's estimate of its distance from the
   * full surface, in mesh units.
   */
  coarse: z
    .object({
      vertices: z.number().int(),
      triangles: z.number().int(),
      bytes: z.number().int(),
      meshBytes: z.number().int(),
      error: z.number(),
      url: z.string(),
    })
    .optional(),
});
export type DatasetRepresentative = z.output<typeof DatasetRepresentativeSchema>;

/** A variable whose derived outputs are not built yet: waiting, being built (with progress), or failed. */
export const DatasetBuildProgressSchema = z.object({
  state: z.enum(["not built", "queued", "building", "failed"]),
  stage: z.string().optional(),
  /** 0-1 while building. */
  fraction: z.number().optional(),
  error: z.string().optional(),
});
export type DatasetBuildProgress = z.output<typeof DatasetBuildProgressSchema>;

export const DatasetBuildSchema = z.union([
  z.object({
    state: z.literal("built"),
    builtAt: z.string(),
    /** How many isovalues the similarity map sampled. */
    isovalues: z.number().int(),
    /** In ascending isovalue order; `meshes/<index>` is the index here. */
    representatives: z.array(DatasetRepresentativeSchema),
  }),
  DatasetBuildProgressSchema,
]);
export type DatasetBuild = z.output<typeof DatasetBuildSchema>;

export const DatasetVariableViewSchema = z.object({
  id: DatasetIdSchema,
  name: z.string(),
  unit: z.string(),
  type: VoxelTypeSchema,
  range: z.tuple([z.number(), z.number()]),
  fileBytes: z.number().int(),
  /** The name to give the volume's bytes (importVolume detects the format from it and the magic). */
  fileName: z.string(),
  /** The data set's defaults with this variable's own over them. */
  defaults: DatasetDefaultsSchema,
  urls: z.object({
    volume: z.string(),
    renderParams: z.string(),
    stats: z.string(),
    similarity: z.string(),
    similarityImage: z.string(),
  }),
  build: DatasetBuildSchema,
});
export type DatasetVariableView = z.output<typeof DatasetVariableViewSchema>;

/** A manifest entry as the API serves it: the shipped fields, its URL, and the variables as views. */
export const DatasetViewSchema = DatasetEntryFieldsSchema.omit({ variables: true }).extend({
  url: z.string(),
  /** Present on a volume an instructor shared to the session's course (never on the shipped catalogue's). */
  courseVolume: z.literal(true).optional(),
  variables: z.array(DatasetVariableViewSchema).min(1),
});
export type DatasetView = z.output<typeof DatasetViewSchema>;

/** GET /api/datasets. */
export const DatasetCatalogueSchema = z.object({ version: z.number().int(), datasets: z.array(DatasetViewSchema) });
export type DatasetCatalogue = z.output<typeof DatasetCatalogueSchema>;

/** GET /api/datasets/status: the background build of derived outputs. */
export const DatasetBuildStatusSchema = z.object({
  queued: z.number().int(),
  building: z.object({ dataset: z.string(), variable: z.string(), stage: z.string(), fraction: z.number() }).nullable(),
  built: z.number().int(),
  failed: z.array(z.object({ dataset: z.string(), variable: z.string(), error: z.string() })),
});
export type DatasetBuildStatus = z.output<typeof DatasetBuildStatusSchema>;

const histogram = z.object({ min: z.number(), max: z.number(), counts: z.array(z.number()) });

/** stats.json: the value histogram (256 bins over the range) the transfer function editor draws, and gradients. */
export const DatasetStatsSchema = z.object({
  dataset: z.string(),
  variable: z.string(),
  dims: vec3,
  type: VoxelTypeSchema,
  spacing: vec3,
  range: z.tuple([z.number(), z.number()]),
  mean: z.number(),
  std: z.number(),
  histogram: histogram.extend({ nonFinite: z.number().int() }),
  gradient: z.object({
    min: z.number(),
    max: z.number(),
    mean: z.number(),
    p50: z.number(),
    p90: z.number(),
    p99: z.number(),
    histogram,
  }),
});
export type DatasetStats = z.output<typeof DatasetStatsSchema>;

/** similarity.json: the isosurface similarity map and where its representatives lie on it. */
export const DatasetSimilaritySchema = z.object({
  dataset: z.string(),
  variable: z.string(),
  /** The sampled isovalues with non-empty isosurfaces, ascending. */
  isovalues: z.array(z.number()),
  /** matrix[i][j]: normalized mutual information of isosurfaces i and j. */
  matrix: z.array(z.array(z.number())),
  representatives: z.array(z.number()),
  representativeIndices: z.array(z.number().int()),
  selectionOrder: z.array(z.number().int()),
  selectionPriority: z.array(z.number()),
  grid: z.object({ dims: vec3, blockSize: z.number() }),
});
export type DatasetSimilarity = z.output<typeof DatasetSimilaritySchema>;

/** The body of a 503 while a derived output is being built: the usual error and the build's progress. */
export const DatasetBuildingErrorSchema = z.object({
  error: z.object({ code: z.string(), message: z.string() }),
  build: z.object({ state: z.string(), stage: z.string().nullable(), fraction: z.number() }).optional(),
});
export type DatasetBuildingError = z.output<typeof DatasetBuildingErrorSchema>;
