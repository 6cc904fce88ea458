import { describe, expect, it } from "vitest";
import { marchingCubes } from "../marching-cubes/marching-cubes.ts";
import type { IsosurfaceMesh } from "../marching-cubes/mesh-builder.ts";
import { marschnerLobb, sampleField } from "../testing/fields.ts";
import { decodeCompressedMesh, encodeCompressedMesh, readCompressedMeshInfo } from "./compressed-mesh.ts";
import { MeshFormatError } from "./mesh-codec.ts";

// Each vertex named by its quantum on the stored box: the same integers for an original vertex and its decoding.
function keys(positions: Float32Array, lo: number[], step: number[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < positions.length; i += 3)
    out.push([0, 1, 2].map((k) => Math.round((positions[i + k]! - lo[k]!) / step[k]!)).join(","));
  return out;
}

/** Every triangle as its three vertex keys, rotated to start at the least (winding kept), sorted. */
function triangleSet(mesh: IsosurfaceMesh, vertexKeys: string[]): string[] {
  const out: string[] = [];
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const k = [0, 1, 2].map((j) => vertexKeys[mesh.indices[t + j]!]!);
    const first = k.indexOf([...k].sort()[0]!);
    out.push([k[first], k[(first + 1) % 3], k[(first + 2) % 3]].join(" "));
  }
  return out.sort();
}

describe("VVM2 mesh codec (meshoptimizer)", () => {
  const mesh = marchingCubes(marschnerLobb(48), 0.5);

  it("decodes normals facing every octant within 1 degree (the octahedron's folded half included)", async () => {
    const sphere = marchingCubes(
      sampleField([24, 24, 24], [1, 1, 1], (x, y, z) => Math.hypot(x - 11.3, y - 11.6, z - 11.4)),
      8,
    );
    const octants = new Set<number>();
    for (let v = 0; v < sphere.normals.length; v += 3)
      octants.add([0, 1, 2].reduce((o, k) => o | ((sphere.normals[v + k]! < 0 ? 1 : 0) << k), 0));
    expect(octants.size).toBe(8);
    const out = await decodeCompressedMesh(await encodeCompressedMesh(sphere, 8));
    const lo = out.boundsMin;
    const step = lo.map((l, k) => (out.boundsMax[k]! - l) / 65535);
    const before = keys(sphere.positions, lo, step);
    const decodedAt = new Map(keys(out.positions, lo, step).map((key, v) => [key, v]));
    let worstDot = 1;
    for (let v = 0; v < before.length; v++) {
      const d = decodedAt.get(before[v]!)!;
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += out.normals[3 * d + k]! * sphere.normals[3 * v + k]!;
      worstDot = Math.min(worstDot, dot);
    }
    expect(worstDot).toBeGreaterThan(Math.cos((1 * Math.PI) / 180));
  });

  it("keeps every triangle with its winding, positions within half a quantum and normals within 1 degree", async () => {
    const bytes = await encodeCompressedMesh(mesh, 0.5);
    const out = await decodeCompressedMesh(bytes);
    expect(out.isovalue).toBe(0.5);
    expect(out.triangles).toBe(mesh.indices.length / 3);
    expect(out.indices.length).toBe(mesh.indices.length);
    expect(out.vertices).toBe(mesh.positions.length / 3);
    const lo = out.boundsMin;
    const step = lo.map((l, k) => (out.boundsMax[k]! - l) / 65535);
    const before = keys(mesh.positions, lo, step);
    const after = keys(out.positions, lo, step);
    expect(triangleSet(out, after)).toEqual(triangleSet(mesh, before));
    // Each original vertex against the decoded vertex of the same quantum.
    const decodedAt = new Map(after.map((key, v) => [key, v]));
    let worst = 0;
    let worstDot = 1;
    for (let v = 0; v < before.length; v++) {
      const d = decodedAt.get(before[v]!)!;
      for (let k = 0; k < 3; k++)
        worst = Math.max(worst, Math.abs(out.positions[3 * d + k]! - mesh.positions[3 * v + k]!) / step[k]!);
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += out.normals[3 * d + k]! * mesh.normals[3 * v + k]!;
      worstDot = Math.min(worstDot, dot);
    }
    // Half a quantum, and a little for float32 rounding of the decoded coordinate.
    expect(worst).toBeLessThanOrEqual(0.5 + 1e-3);
    expect(worstDot).toBeGreaterThan(Math.cos((1 * Math.PI) / 180));
    // Smaller than VVM1 before HTTP compression (10 bytes per vertex, 1-2 per index).
    expect(bytes.length).toBeLessThan((out.vertices * 8 + out.indices.length) * 0.75);
  });

  it("keeps an empty mesh empty and rejects damaged bytes with a reason", async () => {
    const empty = await decodeCompressedMesh(await encodeCompressedMesh(marchingCubes(marschnerLobb(8), 5), 5));
    expect([empty.vertices, empty.triangles, empty.indices.length, empty.positions.length]).toEqual([0, 0, 0, 0]);
    const bytes = await encodeCompressedMesh(mesh, 0.5);
    await expect(decodeCompressedMesh(bytes.subarray(0, bytes.length - 10))).rejects.toThrow(/cut short/);
    const garbled = bytes.slice();
    garbled.fill(0xff, 56, 200);
    await expect(decodeCompressedMesh(garbled)).rejects.toThrow(MeshFormatError);
    expect(() => readCompressedMeshInfo(new Uint8Array(60))).toThrow(/VVM2/);
  });
});
