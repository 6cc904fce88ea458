// What the two mesh formats (VVM1 in mesh-codec.ts, VVM2 in compressed-mesh.ts) share: the first 48 bytes of their
// header (magic, counts, flags, isovalue, float32 box), the box they quantize positions in, and the octahedral
// encoding of normals (Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors",
// JCGT 2014), each format storing the two coordinates at its own precision.
import type { EncodedMeshInfo } from "./mesh-codec.ts";

export class MeshFormatError extends Error {
  override name = "MeshFormatError";
}

type Vec3 = [number, number, number];

/** The axis-aligned box of xyz positions; all zero for no positions. */
export function meshBounds(p: Float32Array): { min: Vec3; max: Vec3 } {
  if (p.length === 0) return { min: [0, 0, 0], max: [0, 0, 0] };
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = p[i + k]!;
      if (v < min[k]!) min[k] = v;
      if (v > max[k]!) max[k] = v;
    }
  }
  return { min, max };
}

/** A unit vector's octahedral coordinates, each in [-1, 1]. */
export function octEncode(x: number, y: number, z: number): [number, number] {
  const l1 = Math.abs(x) + Math.abs(y) + Math.abs(z) || 1;
  let u = x / l1;
  let v = y / l1;
  if (z < 0) {
    const ou = u;
    u = (1 - Math.abs(v)) * (ou >= 0 ? 1 : -1);
    v = (1 - Math.abs(ou)) * (v >= 0 ? 1 : -1);
  }
  return [u, v];
}

/** Writes the unit vector of octahedral coordinates (u, v) at `out[at..at+2]`. */
export function octDecodeInto(u: number, v: number, out: Float32Array, at: number): void {
  let x = u;
  let y = v;
  const z = 1 - Math.abs(x) - Math.abs(y);
  if (z < 0) {
    x = (1 - Math.abs(v)) * (u >= 0 ? 1 : -1);
    y = (1 - Math.abs(u)) * (v >= 0 ? 1 : -1);
  }
  const len = Math.sqrt(x * x + y * y + z * z) || 1;
  out[at] = x / len;
  out[at + 1] = y / len;
  out[at + 2] = z / len;
}

/** The shared header of a mesh in `format` ("VVM1", "VVM2") of `headerBytes` bytes, checked for its magic. */
export function readMeshHeader(bytes: Uint8Array, format: string, headerBytes: number): EncodedMeshInfo {
  if (bytes.length < headerBytes)
    throw new MeshFormatError(`a ${format} mesh needs a ${headerBytes}-byte header, got ${bytes.length} bytes`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = String.fromCharCode(bytes[0]!, bytes[1]!, bytes[2]!, bytes[3]!);
  if (magic !== format) throw new MeshFormatError(`not a ${format} mesh (no "${format}" magic)`);
  return {
    vertices: view.getUint32(4, true),
    triangles: view.getUint32(8, true),
    isovalue: view.getFloat64(16, true),
    boundsMin: [view.getFloat32(24, true), view.getFloat32(28, true), view.getFloat32(32, true)],
    boundsMax: [view.getFloat32(36, true), view.getFloat32(40, true), view.getFloat32(44, true)],
  };
}
