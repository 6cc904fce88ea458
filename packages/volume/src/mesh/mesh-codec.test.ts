import { describe, expect, it } from "vitest";
import { marchingCubes } from "../marching-cubes/marching-cubes.ts";
import { marschnerLobb, sampleField } from "../testing/fields.ts";
import { decodeMesh, encodeMesh, MeshFormatError, readMeshInfo } from "./mesh-codec.ts";
import { encodePly } from "./ply.ts";

describe("VVM1 mesh codec", () => {
  const mesh = marchingCubes(marschnerLobb(48), 0.5);

  it("round-trips indices exactly and positions and normals within their quantization", () => {
    const bytes = encodeMesh(mesh, 0.5);
    const out = decodeMesh(bytes);
    expect(out.isovalue).toBe(0.5);
    expect(Array.from(out.indices)).toEqual(Array.from(mesh.indices));
    const extent = Math.max(...out.boundsMax.map((m, k) => m - out.boundsMin[k]!));
    let worstPosition = 0;
    for (let i = 0; i < mesh.positions.length; i++)
      worstPosition = Math.max(worstPosition, Math.abs(out.positions[i]! - mesh.positions[i]!));
    expect(worstPosition).toBeLessThanOrEqual(extent / 65535);
    let worstDot = 1;
    for (let v = 0; v < mesh.normals.length; v += 3) {
      const dot =
        out.normals[v]! * mesh.normals[v]! +
        out.normals[v + 1]! * mesh.normals[v + 1]! +
        out.normals[v + 2]! * mesh.normals[v + 2]!;
      worstDot = Math.min(worstDot, dot);
    }
    expect(worstDot).toBeGreaterThan(0.99999);
    // About 10 bytes per vertex and under 2 per index.
    expect(bytes.length).toBeLessThan((mesh.positions.length / 3) * 10 + mesh.indices.length * 2 + 64);
  });

  it("decodes normals facing every octant (the octahedron's folded half included)", () => {
    const sphere = marchingCubes(
      sampleField([24, 24, 24], [1, 1, 1], (x, y, z) => Math.hypot(x - 11.3, y - 11.6, z - 11.4)),
      8,
    );
    const octants = new Set<number>();
    for (let v = 0; v < sphere.normals.length; v += 3)
      octants.add([0, 1, 2].reduce((o, k) => o | ((sphere.normals[v + k]! < 0 ? 1 : 0) << k), 0));
    expect(octants.size).toBe(8);
    const out = decodeMesh(encodeMesh(sphere, 8));
    let worstDot = 1;
    for (let v = 0; v < sphere.normals.length; v += 3) {
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += out.normals[v + k]! * sphere.normals[v + k]!;
      worstDot = Math.min(worstDot, dot);
    }
    expect(worstDot).toBeGreaterThan(0.99999);
  });

  it("keeps an empty mesh empty and rejects damaged bytes with a reason", () => {
    const empty = decodeMesh(encodeMesh(marchingCubes(marschnerLobb(8), 5), 5));
    expect(empty.indices.length).toBe(0);
    const bytes = encodeMesh(mesh, 0.5);
    expect(() => decodeMesh(bytes.subarray(0, bytes.length - 10))).toThrow(MeshFormatError);
    expect(() => readMeshInfo(new Uint8Array(60))).toThrow(/VVM1/);
  });
});

describe("PLY", () => {
  it("writes binary little-endian x y z nx ny nz and vertex_indices faces", () => {
    const mesh = marchingCubes(marschnerLobb(16), 0.5);
    const bytes = encodePly(mesh, "iso 0.5");
    const text = new TextDecoder("latin1").decode(bytes.subarray(0, 400));
    const end = text.indexOf("end_header\n") + "end_header\n".length;
    expect(text.slice(0, end)).toBe(
      "ply\nformat binary_little_endian 1.0\ncomment iso 0.5\n" +
        `element vertex ${mesh.positions.length / 3}\n` +
        "property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n" +
        `element face ${mesh.indices.length / 3}\nproperty list uchar int vertex_indices\nend_header\n`,
    );
    const view = new DataView(bytes.buffer, bytes.byteOffset + end);
    expect(view.getFloat32(0, true)).toBe(mesh.positions[0]);
    expect(view.getFloat32(12, true)).toBe(mesh.normals[0]);
    const faces = (mesh.positions.length / 3) * 24;
    expect(view.getUint8(faces)).toBe(3);
    expect(view.getInt32(faces + 1, true)).toBe(mesh.indices[0]);
    expect(bytes.length).toBe(end + (mesh.positions.length / 3) * 24 + (mesh.indices.length / 3) * 13);
  });
});
