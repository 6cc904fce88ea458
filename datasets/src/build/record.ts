// build.json: what one variable's build produced, written last so its presence means the outputs are complete.
// The API serves files only through this record (their sizes, hashes for ETags, content types).
import { readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { createHash } from "node:crypto";
import { COARSE_TRIANGLE_BUDGET } from "@volumevisual/volume";
import { z } from "zod";

/** Bump when the outputs change for the same inputs; every cached build is then out of date. */
export const PIPELINE_VERSION = 4;

export const BuildOptionsSchema = z.object({
  /** Isovalues sampled for the similarity map. */
  isovalues: z.number().int().min(4).max(512).default(128),
  /** Blocks along the longest axis of the distance-field grid. */
  maxBlocks: z.number().int().min(8).max(256).default(48),
  /** Meshes over this many triangles also get a coarse level of detail of this many (volume mesh/coarse-mesh.ts). */
  coarseTriangles: z.number().int().min(100).default(COARSE_TRIANGLE_BUDGET),
});
export type BuildOptions = z.output<typeof BuildOptionsSchema>;
export const DEFAULT_BUILD_OPTIONS: BuildOptions = BuildOptionsSchema.parse({});

export const BuiltFileSchema = z.object({
  bytes: z.number().int().min(0),
  sha256: z.string(),
  contentType: z.string(),
  /** Stored gzip-compressed: served with Content-Encoding: gzip (or inflated for clients that cannot). */
  gzip: z.boolean(),
});
export type BuiltFile = z.output<typeof BuiltFileSchema>;

export const RepresentativeSchema = z.object({
  isovalue: z.number(),
  /** 1 = taken first by the selection (the most representative). */
  rank: z.number().int().min(1),
  vertices: z.number().int().min(0),
  triangles: z.number().int().min(0),
  /** The VVM2 mesh's size before the file's gzip (what a browser holds once the transfer is inflated). */
  meshBytes: z.number().int().min(0),
  file: z.string(),
  /** The coarse level of detail of a mesh over the budget (volume mesh/coarse-mesh.ts); absent for smaller ones. */
  coarse: z
    .object({
      vertices: z.number().int().min(0),
      triangles: z.number().int().min(0),
      meshBytes: z.number().int().min(0),
      /** The simplifier's estimate of its distance from the full surface, in mesh units. */
      error: z.number().min(0),
      file: z.string(),
    })
    .optional(),
});
export type Representative = z.output<typeof RepresentativeSchema>;

export const BuildRecordSchema = z.object({
  pipeline: z.literal(PIPELINE_VERSION),
  stamp: z.string(),
  dataset: z.string(),
  variable: z.string(),
  source: z.object({ file: z.string(), sha256: z.string() }),
  options: BuildOptionsSchema,
  builtAt: z.string(),
  seconds: z.record(z.string(), z.number()),
  volume: z.object({
    dims: z.tuple([z.number(), z.number(), z.number()]),
    type: z.string(),
    spacing: z.tuple([z.number(), z.number(), z.number()]),
    range: z.tuple([z.number(), z.number()]),
  }),
  similarity: z.object({
    isovalues: z.number().int(),
    grid: z.tuple([z.number(), z.number(), z.number()]),
    blockSize: z.number(),
  }),
  representatives: z.array(RepresentativeSchema),
  files: z.record(z.string(), BuiltFileSchema),
});
export type BuildRecord = z.output<typeof BuildRecordSchema>;

export function buildStamp(sourceSha256: string, options: BuildOptions): string {
  return createHash("sha256")
    .update(JSON.stringify({ pipeline: PIPELINE_VERSION, source: sourceSha256, options }))
    .digest("hex")
    .slice(0, 16);
}

/** The record of a finished build in `dir`, or null if there is none (or it is from another pipeline version). */
export async function readBuildRecord(dir: string): Promise<BuildRecord | null> {
  try {
    const parsed = BuildRecordSchema.safeParse(JSON.parse(await readFile(resolve(dir, "build.json"), "utf8")));
    return parsed.success ? parsed.data : null;
  } catch {
    return null;
  }
}
