// The in-memory volume every part of the product shares: a regular grid of scalar samples, x fastest, with the
// physical spacing between samples and the position of the first one. Importers produce it; marching cubes,
// histograms, similarity maps, the GPU upload and the CPU reference renderer consume it.

export const VOXEL_TYPES = ["uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"] as const;
export type VoxelType = (typeof VOXEL_TYPES)[number];

export type VoxelArray =
  Uint8Array | Int8Array | Uint16Array | Int16Array | Uint32Array | Int32Array | Float32Array | Float64Array;

export type Vec3 = readonly [number, number, number];

export interface Volume {
  /** Samples along x, y and z. */
  readonly dims: Vec3;
  /** Distance between neighbouring samples along x, y and z, in the data's physical unit (often mm). */
  readonly spacing: Vec3;
  /** Physical position of sample (0, 0, 0). */
  readonly origin: Vec3;
  readonly type: VoxelType;
  /** dims[0] * dims[1] * dims[2] samples, index = x + dims[0] * (y + dims[1] * z). */
  readonly data: VoxelArray;
  /** Smallest and largest finite sample, in data units. */
  readonly range: readonly [number, number];
}

export const BYTES_PER_VOXEL: Record<VoxelType, number> = {
  uint8: 1,
  int8: 1,
  uint16: 2,
  int16: 2,
  uint32: 4,
  int32: 4,
  float32: 4,
  float64: 8,
};

const VOXEL_ARRAYS = {
  uint8: Uint8Array,
  int8: Int8Array,
  uint16: Uint16Array,
  int16: Int16Array,
  uint32: Uint32Array,
  int32: Int32Array,
  float32: Float32Array,
  float64: Float64Array,
} as const;

/** A typed array of `type`: `count` zeroed voxels, or a view of `buffer`'s bytes in the host's byte order. */
export function voxelArray(type: VoxelType, countOrBuffer: number | ArrayBuffer): VoxelArray {
  const Array = VOXEL_ARRAYS[type];
  return typeof countOrBuffer === "number" ? new Array(countOrBuffer) : new Array(countOrBuffer);
}

export function voxelCount(dims: Vec3): number {
  return dims[0] * dims[1] * dims[2];
}

/** Smallest and largest finite value; [0, 0] for an empty or all-NaN array. */
export function valueRange(data: ArrayLike<number>): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < data.length; i++) {
    const v = data[i] as number;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return Number.isFinite(min) && Number.isFinite(max) ? [min, max] : [0, 0];
}

/** Builds a Volume, checking that the sample count matches the dimensions. */
export function createVolume(init: {
  dims: Vec3;
  data: VoxelArray;
  type: VoxelType;
  spacing?: Vec3;
  origin?: Vec3;
  range?: readonly [number, number];
}): Volume {
  const expected = voxelCount(init.dims);
  if (init.data.length !== expected) {
    throw new RangeError(`volume of ${init.dims.join("x")} needs ${expected} samples, got ${init.data.length}`);
  }
  return {
    dims: init.dims,
    spacing: init.spacing ?? [1, 1, 1],
    origin: init.origin ?? [0, 0, 0],
    type: init.type,
    data: init.data,
    range: init.range ?? valueRange(init.data),
  };
}
