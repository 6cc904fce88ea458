import { describe, expect, it } from "vitest";
import { marchingCubes } from "../marching-cubes/marching-cubes.ts";
import type { IsosurfaceMesh } from "../marching-cubes/mesh-builder.ts";
import { marschnerLobb, sampleField } from "../testing/fields.ts";
import { COARSE_TRIANGLE_BUDGET, simplifyMesh } from "./coarse-mesh.ts";
import { decodeCompressedMesh, encodeCompressedMesh } from "./compressed-mesh.ts";

const C = [47.3, 47.6, 47.4];
const R = 40;
// A distance field: its isosurface at R is the sphere of radius R about C, whatever the grid.
const sphere = marchingCubes(
  sampleField([96, 96, 96], [1, 1, 1], (x, y, z) => Math.hypot(x - C[0]!, y - C[1]!, z - C[2]!)),
  R,
);

/** The largest distance from the sphere of a triangle's centroid: where a flat triangle is farthest from it. */
function sphereDeviation(mesh: IsosurfaceMesh): number {
  let most = 0;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const c = [0, 1, 2].map((k) => {
      let sum = 0;
      for (let j = 0; j < 3; j++) sum += mesh.positions[3 * mesh.indices[t + j]! + k]!;
      return sum / 3 - C[k]!;
    });
    most = Math.max(most, Math.abs(Math.hypot(c[0]!, c[1]!, c[2]!) - R));
  }
  return most;
}

describe("coarse level of detail (meshoptimizer's simplifier)", () => {
  it("simplifies a sphere of 60,348 triangles to exactly the budget, within its stated error of the surface", async () => {
    expect(sphere.indices.length / 3).toBe(60_348);
    const coarse = (await simplifyMesh(sphere, 20_000))!;
    expect(coarse.mesh.indices.length / 3).toBe(20_000);
    // The vertices are the full mesh's own (edge collapses onto existing vertices): normals and placement are kept.
    expect(coarse.mesh.positions).toBe(sphere.positions);
    expect(coarse.mesh.normals).toBe(sphere.normals);
    // The stated error, in voxels: the simplifier's estimate of the distance it moved the surface.
    expect(coarse.error).toBeCloseTo(0.0207, 3);
    // Between its vertices the coarse surface stays within three times the stated error of the true sphere, beyond
    // what the full mesh's own flat triangles already depart from it.
    const full = sphereDeviation(sphere);
    expect(full).toBeCloseTo(0.0086, 3);
    expect(sphereDeviation(coarse.mesh)).toBeLessThanOrEqual(full + 3 * coarse.error);
    // A smaller budget costs a larger error.
    const coarser = (await simplifyMesh(sphere, 5_000))!;
    expect(coarser.mesh.indices.length / 3).toBe(5_000);
    expect(coarser.error).toBeGreaterThan(3 * coarse.error);
    expect(sphereDeviation(coarser.mesh)).toBeLessThanOrEqual(full + 3 * coarser.error);
  });

  it("leaves a mesh within the budget alone, and caps Marschner-Lobb at its budget", async () => {
    expect(await simplifyMesh(sphere, 60_348)).toBeNull();
    expect(await simplifyMesh(sphere)).toBeNull();
    expect(COARSE_TRIANGLE_BUDGET).toBe(100_000);
    const ml = marchingCubes(marschnerLobb(64), 0.5);
    expect(ml.indices.length / 3).toBe(57_074);
    const coarse = (await simplifyMesh(ml, 10_000))!;
    expect(coarse.mesh.indices.length / 3).toBe(9_999);
    // It travels as any mesh does: VVM2 keeps exactly the vertices its triangles use.
    const decoded = await decodeCompressedMesh(await encodeCompressedMesh(coarse.mesh, 0.5));
    expect(decoded.triangles).toBe(9_999);
    expect(decoded.vertices).toBe(new Set(coarse.mesh.indices).size);
  });

  it("clusters a very large mesh instead, within the budget and its stated error", async () => {
    const coarse = (await simplifyMesh(sphere, 20_000, { clusterAbove: 0 }))!;
    expect(coarse.mesh.indices.length / 3).toBe(19_608);
    expect(coarse.mesh.positions).toBe(sphere.positions);
    expect(coarse.error).toBeCloseTo(0.0682, 3);
    expect(sphereDeviation(coarse.mesh)).toBeLessThanOrEqual(sphereDeviation(sphere) + 3 * coarse.error);
  });

  it("keeps a tangle of open sheets that a whole-mesh prune would remove entirely", async () => {
    const sheets = marchingCubes(
      sampleField(
        [64, 64, 64],
        [1, 1, 1],
        (x, y, z) => Math.sin(x / 1.5) * Math.cos(y / 1.7) * Math.sin(z / 1.3) + 0.3 * Math.sin((x + y + z) / 5),
      ),
      0.1,
    );
    expect(sheets.indices.length / 3).toBe(234_966);
    // Edge collapses stop at the error limit; clustering then reaches the budget without emptying the surface.
    const coarse = (await simplifyMesh(sheets, 1_000))!;
    expect(coarse.mesh.indices.length / 3).toBe(718);
    expect(coarse.error).toBeCloseTo(4.895, 2);
    expect((await simplifyMesh(sheets, 20_000))!.mesh.indices.length / 3).toBe(19_990);
  });
});
