// A representative isosurface's coarse level of detail: the same surface simplified by meshoptimizer's edge-collapse
// simplifier (Garland and Heckbert's quadric error metric; MeshoptSimplifier, WASM embedded in the npm package) down
// to a triangle budget that a software rasterizer (SwiftShader, the study bench's headless Chromium) uploads and
// draws in a fraction of a second. The study page shows it first and swaps in the full mesh when that arrives
// (apps/web/src/study/data/mesh-levels.ts).
//  - Vertices are a subset of the full mesh's (edge collapses onto existing vertices), so their gradient normals
//    stay valid and every coarse vertex lies on the full surface.
//  - `error` is the simplifier's own estimate of the coarse surface's distance from the full one, in the mesh's units
//    (its relative error times getScale, the mesh's extent); packages/volume/src/mesh/coarse-mesh.test.ts checks it
//    against a sphere whose distance is known.
//  - The budget is a cap: when edge collapses stop short of it (topology, or the error limit below) or the mesh is
//    very large, meshoptimizer's sloppy simplifier (vertex clustering onto existing vertices) makes the level instead.
import { MeshoptSimplifier } from "meshoptimizer/simplifier";
import type { IsosurfaceMesh } from "../marching-cubes/mesh-builder.ts";

/**
 * Triangles of a coarse mesh. The study bench's engine and richtmyer-meshkov meshes (0.6-3.4 million triangles)
 * reach SwiftShader's screen in 5-10 s; at this size a mesh is about 0.5 MB on the wire and is drawn in well under a
 * second on two cores (docs/study-bench.md, "Coarse meshes first").
 */
export const COARSE_TRIANGLE_BUDGET = 100_000;

/**
 * Edge collapses stop at this error (2% of the mesh's extent): a surface too detailed to reach the budget within it
 * is clustered instead.
 */
const MAX_RELATIVE_ERROR = 0.02;
/**
 * Above this many triangles the mesh is clustered at once (simplifySloppy: seconds, where edge collapses take tens of
 * seconds on richtmyer-meshkov's 3-4 million triangles and still stop short of the budget at 1% error).
 */
const CLUSTER_ABOVE = 1_000_000;

export interface CoarseMesh {
  mesh: IsosurfaceMesh;
  /** The simplifier's estimate of the distance between the coarse and the full surface, in mesh units. */
  error: number;
}

/**
 * The mesh simplified to at most `budget` triangles, or null when it has no more than that already (the full mesh
 * is then its own first level).
 */
export async function simplifyMesh(
  mesh: IsosurfaceMesh,
  budget = COARSE_TRIANGLE_BUDGET,
  options: { clusterAbove?: number } = {},
): Promise<CoarseMesh | null> {
  const triangles = mesh.indices.length / 3;
  if (triangles <= budget) return null;
  await MeshoptSimplifier.ready;
  const scale = MeshoptSimplifier.getScale(mesh.positions, 3);
  const target = budget * 3;
  let indices: Uint32Array | null = null;
  let relative = 0;
  if (triangles <= (options.clusterAbove ?? CLUSTER_ABOVE)) {
    // No Prune flag: an isosurface of many small pieces (droplets, noise) would lose them all, not just the specks.
    [indices, relative] = MeshoptSimplifier.simplify(mesh.indices, mesh.positions, 3, target, MAX_RELATIVE_ERROR);
  }
  if (!indices || indices.length > target) {
    [indices, relative] = MeshoptSimplifier.simplifySloppy(mesh.indices, mesh.positions, 3, null, target, 1);
  }
  // Clustering can leave nothing of a surface made only of pieces smaller than its cells: then no coarse level.
  if (indices.length === 0) return null;
  return {
    mesh: { positions: mesh.positions, normals: mesh.normals, indices },
    error: relative * scale,
  };
}
