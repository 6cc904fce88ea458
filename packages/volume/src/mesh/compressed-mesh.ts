// The isosurface mesh format on the wire ("VVM2"): quantized, reordered and compressed by meshoptimizer's vertex
// and index codecs (the codecs glTF's EXT_meshopt_compression uses; its WASM is embedded in the npm package), then
// gzip on top when stored. About 2-3 bytes per vertex and 1-2 bytes per triangle for marching-cubes surfaces.
//  - positions: 16 bits per axis over the mesh's float32 bounding box; each decoded coordinate is within half a
//    quantum, (max - min) / 131070 on its axis (plus float32 rounding), of the original;
//  - normals: octahedron-encoded in two signed bytes (Cigolle et al., "A Survey of Efficient Representations for
//    Independent Unit Vectors", JCGT 2014), within 1 degree of the original direction;
//  - triangles: reordered for the vertex cache and vertices for fetch order (meshopt reorderMesh), so the mesh is
//    the same surface with the same triangles (same count, same vertex triples and winding), in another order.
// All numbers little-endian. Layout:
//   0  "VVM2"            4  u32 vertices   8  u32 triangles   12 u32 flags (bit 0: normals)
//   16 f64 isovalue      24 f32[3] box min 36 f32[3] box max   48 u32 vertex stream bytes  52 u32 index stream bytes
//   56 the meshopt vertex stream (8-byte vertices: u16 x, y, z, i8 normal u, v), then the meshopt index stream.
import { MeshoptDecoder } from "meshoptimizer/decoder";
import { MeshoptEncoder } from "meshoptimizer/encoder";
import type { IsosurfaceMesh } from "../marching-cubes/mesh-builder.ts";
import type { DecodedMesh, EncodedMeshInfo } from "./mesh-codec.ts";
import { MeshFormatError, meshBounds, octDecodeInto, octEncode, readMeshHeader } from "./mesh-parts.ts";

const MAGIC = 0x324d5656; // "VVM2" little-endian
const HEADER = 56;
const STRIDE = 8;

const toByte = (x: number) => Math.max(-127, Math.min(127, Math.round(x * 127)));

/** The mesh as VVM2 bytes (meshoptimizer's encoder is WASM, instantiated on first use). */
export async function encodeCompressedMesh(mesh: IsosurfaceMesh, isovalue: number): Promise<Uint8Array> {
  await MeshoptEncoder.ready;
  const triangles = mesh.indices.length / 3;
  const withNormals = mesh.normals.length === mesh.positions.length && mesh.positions.length > 0;
  const indices = new Uint32Array(mesh.indices);
  // remap[old] = new vertex (0xffffffff for a vertex no triangle uses: it is dropped); indices are rewritten.
  const [remap, vertices] = triangles > 0 ? MeshoptEncoder.reorderMesh(indices, true, false) : [new Uint32Array(0), 0];
  const used = new Float32Array(vertices * 3);
  const usedNormals = new Float32Array(withNormals ? vertices * 3 : 0);
  for (let old = 0; old < remap.length; old++) {
    const n = remap[old]!;
    if (n === 0xffffffff) continue;
    used.set(mesh.positions.subarray(3 * old, 3 * old + 3), 3 * n);
    if (withNormals) usedNormals.set(mesh.normals.subarray(3 * old, 3 * old + 3), 3 * n);
  }
  const header = new ArrayBuffer(HEADER);
  const view = new DataView(header);
  const { min, max } = meshBounds(used);
  for (let k = 0; k < 3; k++) {
    view.setFloat32(24 + 4 * k, min[k]!, true);
    view.setFloat32(36 + 4 * k, max[k]!, true);
  }
  // Quantize against the float32 box that is stored, so decoding uses the same numbers.
  const lo = [0, 1, 2].map((k) => view.getFloat32(24 + 4 * k, true));
  const hi = [0, 1, 2].map((k) => view.getFloat32(36 + 4 * k, true));
  const scale = lo.map((l, k) => (hi[k]! > l ? 65535 / (hi[k]! - l) : 0));
  const packed = new DataView(new ArrayBuffer(vertices * STRIDE));
  for (let v = 0; v < vertices; v++) {
    for (let k = 0; k < 3; k++) {
      const q = Math.round((used[3 * v + k]! - lo[k]!) * scale[k]!);
      packed.setUint16(v * STRIDE + 2 * k, Math.min(65535, Math.max(0, q)), true);
    }
    if (withNormals) {
      const [u, w] = octEncode(usedNormals[3 * v]!, usedNormals[3 * v + 1]!, usedNormals[3 * v + 2]!);
      packed.setInt8(v * STRIDE + 6, toByte(u));
      packed.setInt8(v * STRIDE + 7, toByte(w));
    }
  }
  const vertexStream =
    vertices > 0
      ? MeshoptEncoder.encodeVertexBuffer(new Uint8Array(packed.buffer), vertices, STRIDE)
      : new Uint8Array(0);
  const indexStream =
    triangles > 0
      ? MeshoptEncoder.encodeIndexBuffer(new Uint8Array(indices.buffer), indices.length, 4)
      : new Uint8Array(0);
  view.setUint32(0, MAGIC, true);
  view.setUint32(4, vertices, true);
  view.setUint32(8, triangles, true);
  view.setUint32(12, withNormals ? 1 : 0, true);
  view.setFloat64(16, isovalue, true);
  view.setUint32(48, vertexStream.length, true);
  view.setUint32(52, indexStream.length, true);
  const out = new Uint8Array(HEADER + vertexStream.length + indexStream.length);
  out.set(new Uint8Array(header), 0);
  out.set(vertexStream, HEADER);
  out.set(indexStream, HEADER + vertexStream.length);
  return out;
}

export function readCompressedMeshInfo(bytes: Uint8Array): EncodedMeshInfo {
  return readMeshHeader(bytes, "VVM2", HEADER);
}

/** The mesh in VVM2 `bytes` (meshoptimizer's decoder is WASM, instantiated on first use). */
export async function decodeCompressedMesh(bytes: Uint8Array): Promise<DecodedMesh> {
  const info = readCompressedMeshInfo(bytes);
  await MeshoptDecoder.ready;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const withNormals = (view.getUint32(12, true) & 1) === 1;
  const vertexBytes = view.getUint32(48, true);
  const indexBytes = view.getUint32(52, true);
  const { vertices, triangles } = info;
  const need = HEADER + vertexBytes + indexBytes;
  if (bytes.length < need) throw new MeshFormatError(`the mesh is cut short: ${bytes.length} of ${need} bytes`);
  const packed = new Uint8Array(vertices * STRIDE);
  const indices = new Uint32Array(triangles * 3);
  try {
    if (vertices > 0)
      MeshoptDecoder.decodeVertexBuffer(packed, vertices, STRIDE, bytes.subarray(HEADER, HEADER + vertexBytes));
    if (triangles > 0)
      MeshoptDecoder.decodeIndexBuffer(
        new Uint8Array(indices.buffer),
        indices.length,
        4,
        bytes.subarray(HEADER + vertexBytes, need),
      );
  } catch (err) {
    throw new MeshFormatError(`the mesh's streams do not decode: ${err instanceof Error ? err.message : String(err)}`);
  }
  for (let i = 0; i < indices.length; i++)
    if (indices[i]! >= vertices) throw new MeshFormatError(`index ${indices[i]} is outside the ${vertices} vertices`);
  const pv = new DataView(packed.buffer);
  const positions = new Float32Array(vertices * 3);
  const normals = new Float32Array(withNormals ? vertices * 3 : 0);
  const lo = info.boundsMin;
  const step = lo.map((l, k) => (info.boundsMax[k]! - l) / 65535);
  for (let v = 0; v < vertices; v++) {
    const at = v * STRIDE;
    positions[3 * v] = lo[0] + pv.getUint16(at, true) * step[0]!;
    positions[3 * v + 1] = lo[1] + pv.getUint16(at + 2, true) * step[1]!;
    positions[3 * v + 2] = lo[2] + pv.getUint16(at + 4, true) * step[2]!;
    if (withNormals) {
      octDecodeInto(pv.getInt8(at + 6) / 127, pv.getInt8(at + 7) / 127, normals, 3 * v);
    }
  }
  return { ...info, positions, normals, indices };
}
