// Isosurface similarity maps (Bruckner and Moeller, "Isosurface Similarity Maps", EuroVis 2010; computed the way
// Imre, Tao, Wang et al. do in "Efficient GPU-accelerated computation of isosurface similarity maps", PacificVis
// 2017). docs/similarity-maps.md in this package writes the algorithm down.
//
// computeSimilarityMap runs the work through a SimilarityRunner: inline by default, or worker threads (Node:
// createSimilarityWorkers in "@volumevisual/volume/node"; a browser can wrap Web Workers around
// runSimilarityTask the same way).
import type { Volume } from "../volume.ts";
import { DEFAULT_MAX_BLOCKS, blockGrid, sampleIsovalues } from "./blocks.ts";
import { DEFAULT_REPRESENTATIVES, selectRepresentatives, type RepresentativeOptions } from "./representatives.ts";
import {
  runSimilarityTask,
  type FieldsResult,
  type PairsResult,
  type SimilarityResult,
  type SimilarityTask,
} from "./tasks.ts";

export interface SimilarityRunner {
  /** Tasks that can run at the same time. */
  readonly concurrency: number;
  run(task: SimilarityTask): Promise<SimilarityResult>;
  /** A buffer tasks may write into without copies (a SharedArrayBuffer where the platform allows). */
  allocate(bytes: number): Uint8Array;
}

export const inlineRunner: SimilarityRunner = {
  concurrency: 1,
  run: (task) => Promise.resolve(runSimilarityTask(task)),
  allocate: (bytes) => new Uint8Array(bytes),
};

export interface SimilarityMapOptions {
  /** Isovalues sampled evenly over the value range before empty ones are dropped (default 128). */
  isovalues?: number;
  /** Blocks along the longest axis of the distance-field grid (default DEFAULT_MAX_BLOCKS, 48). */
  maxBlocks?: number;
  representatives?: RepresentativeOptions;
  runner?: SimilarityRunner;
  /** Called as work completes: `done` of `total` tasks in the stage. */
  onProgress?: (stage: "fields" | "pairs", done: number, total: number) => void;
}

export interface SimilarityMap {
  /** The sampled isovalues with non-empty isosurfaces, ascending, in data units. */
  isovalues: number[];
  /** matrix[i][j]: normalized mutual information of the distance fields of isosurfaces i and j. */
  matrix: number[][];
  /** The representative isovalues, ascending, in data units. */
  representatives: number[];
  /** Their positions in `isovalues`, ascending. */
  representativeIndices: number[];
  /** Positions in `isovalues` in the order the greedy selection took them (most representative first). */
  selectionOrder: number[];
  /** The priority each had when it was selected (Bruckner and Moeller's, after the divisions). */
  selectionPriority: number[];
  /** The distance-field grid: blocks per axis and cells per block. */
  grid: { dims: [number, number, number]; blockSize: number };
}

/** Splits rows of a triangular matrix into `parts` chunks of about equal work (row i costs n - i). */
function balancedRows(n: number, parts: number): number[][] {
  const chunks = Array.from({ length: Math.max(1, Math.min(parts, n)) }, () => ({ rows: [] as number[], load: 0 }));
  for (let i = 0; i < n; i++) {
    const target = chunks.reduce((a, b) => (b.load < a.load ? b : a));
    target.rows.push(i);
    target.load += n - i;
  }
  return chunks.map((c) => c.rows).filter((r) => r.length > 0);
}

export async function computeSimilarityMap(volume: Volume, options: SimilarityMapOptions = {}): Promise<SimilarityMap> {
  const runner = options.runner ?? inlineRunner;
  const progress = options.onProgress ?? (() => undefined);
  const grid = blockGrid(volume, options.maxBlocks ?? DEFAULT_MAX_BLOCKS);
  const cells = grid.dims[0] * grid.dims[1] * grid.dims[2];
  const sampled = sampleIsovalues(volume.range, options.isovalues ?? 128);
  const bins = runner.allocate(sampled.length * cells);

  // Distance fields, a chunk of isovalues per task.
  const fieldChunks = Math.min(sampled.length, runner.concurrency * 4);
  const perChunk = Math.ceil(sampled.length / Math.max(1, fieldChunks));
  const entropy = new Array<number>(sampled.length).fill(-1);
  let done = 0;
  const fieldTasks: Promise<void>[] = [];
  for (let start = 0; start < sampled.length; start += perChunk) {
    const count = Math.min(perChunk, sampled.length - start);
    const view = bins.subarray(start * cells, (start + count) * cells);
    fieldTasks.push(
      runner
        .run({ kind: "fields", grid, isovalues: sampled.slice(start, start + count), bins: view })
        .then((result) => {
          const r = result as FieldsResult;
          // SharedArrayBuffer is not even defined in a browser page that is not cross-origin isolated.
          const shared = typeof SharedArrayBuffer !== "undefined" && r.bins.buffer instanceof SharedArrayBuffer;
          if (r.bins.buffer !== bins.buffer && !shared) bins.set(r.bins, start * cells);
          r.entropy.forEach((h, k) => (entropy[start + k] = h));
          progress("fields", ++done, Math.ceil(sampled.length / perChunk));
        }),
    );
  }
  await Promise.all(fieldTasks);

  const fields = entropy.flatMap((h, f) => (h >= 0 ? [f] : []));
  const n = fields.length;
  const matrix = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const fieldEntropy = fields.map((f) => entropy[f] as number);
  const chunks = balancedRows(n, runner.concurrency * 4);
  done = 0;
  await Promise.all(
    chunks.map((rows) =>
      runner.run({ kind: "pairs", bins, cells, fields, entropy: fieldEntropy, rows }).then((result) => {
        const r = result as PairsResult;
        let at = 0;
        for (const i of r.rows) {
          for (let j = i; j < n; j++) {
            const v = r.values[at++] as number;
            (matrix[i] as number[])[j] = v;
            (matrix[j] as number[])[i] = v;
          }
        }
        progress("pairs", ++done, chunks.length);
      }),
    ),
  );

  const isovalues = fields.map((f) => sampled[f] as number);
  const selection = selectRepresentatives(matrix, { ...DEFAULT_REPRESENTATIVES, ...options.representatives });
  const selectionOrder = selection.order;
  const representativeIndices = [...selectionOrder].sort((a, b) => a - b);
  return {
    isovalues,
    matrix,
    representatives: representativeIndices.map((i) => isovalues[i] as number),
    representativeIndices,
    selectionOrder,
    selectionPriority: selection.priorities,
    grid: { dims: grid.dims, blockSize: grid.blockSize },
  };
}
