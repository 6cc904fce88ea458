// A compact binary form of an isosurface mesh for the browser ("VVM1"), about 8 bytes per vertex plus 1-2 bytes
// per index before HTTP compression, decoded with a few linear loops:
//  - positions quantized to 16 bits per axis inside the mesh's bounding box (error <= box / 131070);
//  - normals octahedron-encoded in two 16-bit signed values (Cigolle et al., "A Survey of Efficient
//    Representations for Independent Unit Vectors", JCGT 2014);
//  - indices as zigzag deltas from the previous index in LEB128 varints (marching cubes emits neighbours close
//    together, so most take one byte).
// All numbers little-endian. Layout:
//   0  "VVM1"            4  u32 vertices   8  u32 triangles   12 u32 flags (bit 0: normals)
//   16 f64 isovalue      24 f32[3] box min 36 f32[3] box max   48 u32 index bytes
//   52 u16[3 * vertices] positions, then i16[2 * vertices] normals (if any), then the index varints.
import type { IsosurfaceMesh } from "../marching-cubes/mesh-builder.ts";
import { MeshFormatError, meshBounds, octDecodeInto, octEncode, readMeshHeader } from "./mesh-parts.ts";

export { MeshFormatError } from "./mesh-parts.ts";

const MAGIC = 0x314d5656; // "VVM1" little-endian (readMeshHeader checks it as text)
const HEADER = 52;

export interface EncodedMeshInfo {
  isovalue: number;
  vertices: number;
  triangles: number;
  boundsMin: [number, number, number];
  boundsMax: [number, number, number];
}

export interface DecodedMesh extends IsosurfaceMesh, EncodedMeshInfo {}

export function encodeMesh(mesh: IsosurfaceMesh, isovalue: number): Uint8Array {
  const vertices = mesh.positions.length / 3;
  const triangles = mesh.indices.length / 3;
  const withNormals = mesh.normals.length === mesh.positions.length && vertices > 0;
  const { min, max } = meshBounds(mesh.positions);
  // Worst case 5 bytes per index.
  const varints = new Uint8Array(mesh.indices.length * 5);
  let n = 0;
  let prev = 0;
  for (let i = 0; i < mesh.indices.length; i++) {
    const idx = mesh.indices[i] as number;
    const d = idx - prev;
    prev = idx;
    let z = d >= 0 ? d * 2 : -d * 2 - 1;
    while (z >= 0x80) {
      varints[n++] = (z & 0x7f) | 0x80;
      z = Math.floor(z / 128);
    }
    varints[n++] = z;
  }
  const vertexBytes = vertices * 6 + (withNormals ? vertices * 4 : 0);
  const out = new Uint8Array(HEADER + vertexBytes + n);
  const view = new DataView(out.buffer);
  view.setUint32(0, MAGIC, true);
  view.setUint32(4, vertices, true);
  view.setUint32(8, triangles, true);
  view.setUint32(12, withNormals ? 1 : 0, true);
  view.setFloat64(16, isovalue, true);
  for (let k = 0; k < 3; k++) {
    view.setFloat32(24 + 4 * k, min[k]!, true);
    view.setFloat32(36 + 4 * k, max[k]!, true);
  }
  view.setUint32(48, n, true);
  // Quantize against the float32 box that is stored, so decoding uses the same numbers.
  const lo = [view.getFloat32(24, true), view.getFloat32(28, true), view.getFloat32(32, true)];
  const hi = [view.getFloat32(36, true), view.getFloat32(40, true), view.getFloat32(44, true)];
  const scale = lo.map((l, k) => (hi[k]! > l ? 65535 / (hi[k]! - l) : 0));
  let at = HEADER;
  for (let i = 0; i < vertices * 3; i++) {
    const k = i % 3;
    const q = Math.round(((mesh.positions[i] as number) - lo[k]!) * scale[k]!);
    view.setUint16(at, Math.min(65535, Math.max(0, q)), true);
    at += 2;
  }
  if (withNormals) {
    for (let v = 0; v < vertices; v++) {
      const [u, w] = octEncode(mesh.normals[3 * v]!, mesh.normals[3 * v + 1]!, mesh.normals[3 * v + 2]!);
      view.setInt16(at, Math.round(u * 32767), true);
      view.setInt16(at + 2, Math.round(w * 32767), true);
      at += 4;
    }
  }
  out.set(varints.subarray(0, n), at);
  return out;
}

export function readMeshInfo(bytes: Uint8Array): EncodedMeshInfo {
  return readMeshHeader(bytes, "VVM1", HEADER);
}

export function decodeMesh(bytes: Uint8Array): DecodedMesh {
  const info = readMeshInfo(bytes);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const withNormals = (view.getUint32(12, true) & 1) === 1;
  const indexBytes = view.getUint32(48, true);
  const { vertices, triangles } = info;
  const need = HEADER + vertices * 6 + (withNormals ? vertices * 4 : 0) + indexBytes;
  if (bytes.length < need) throw new MeshFormatError(`the mesh is cut short: ${bytes.length} of ${need} bytes`);
  const positions = new Float32Array(vertices * 3);
  const lo = info.boundsMin;
  const step = lo.map((l, k) => (info.boundsMax[k]! - l) / 65535);
  let at = HEADER;
  for (let i = 0; i < vertices * 3; i++, at += 2) positions[i] = lo[i % 3]! + view.getUint16(at, true) * step[i % 3]!;
  const normals = new Float32Array(withNormals ? vertices * 3 : 0);
  if (withNormals) {
    for (let v = 0; v < vertices; v++, at += 4) {
      octDecodeInto(view.getInt16(at, true) / 32767, view.getInt16(at + 2, true) / 32767, normals, 3 * v);
    }
  }
  const indices = new Uint32Array(triangles * 3);
  const end = at + indexBytes;
  let prev = 0;
  for (let i = 0; i < indices.length; i++) {
    let z = 0;
    let mul = 1;
    for (;;) {
      if (at >= end) throw new MeshFormatError("the mesh's index stream ends early");
      const b = bytes[at++] as number;
      z += (b & 0x7f) * mul;
      if (b < 0x80) break;
      mul *= 128;
    }
    prev += z % 2 === 0 ? z / 2 : -(z + 1) / 2;
    if (prev < 0 || prev >= vertices) throw new MeshFormatError(`index ${prev} is outside the ${vertices} vertices`);
    indices[i] = prev;
  }
  return { ...info, positions, normals, indices };
}
