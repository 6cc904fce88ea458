// Empty-space skipping for the raycaster (chunks/empty-space.glsl): the volume is cut into blocks of BLOCK_SIZE
// voxels along each axis; a block is empty when the transfer function gives zero opacity to every value its
// samples can take. A trilinear sample in block b (index in [b * B, (b + 1) * B)) reads voxels b * B to
// (b + 1) * B inclusive, so the block's range covers those; the table lookup reads the two entries around a value,
// so one more entry either side counts. Skipping such samples changes nothing: the image tests compare against the
// CPU reference, which skips nothing.
import type { Volume } from "@volumevisual/volume";

export const BLOCK_SIZE = 8;

export interface BlockRanges {
  /** Blocks along x, y, z: ceil((dims - 1) / BLOCK_SIZE). */
  readonly blocks: readonly [number, number, number];
  /** Per block (x fastest): the smallest and largest normalized value its samples can take. */
  readonly min: Float32Array;
  readonly max: Float32Array;
}

export function blockRanges(volume: Volume): BlockRanges {
  const [nx, ny, nz] = volume.dims;
  const blocks = [nx, ny, nz].map((n) => Math.max(1, Math.ceil((n - 1) / BLOCK_SIZE))) as [number, number, number];
  const [bx, by, bz] = blocks;
  const [lo, hi] = volume.range;
  const k = hi > lo ? 1 / (hi - lo) : 0;
  const data = volume.data;
  // Block b along an axis of n samples covers samples b * B to (b + 1) * B inclusive (a sample on a block boundary
  // belongs to both blocks), the last block up to n - 1. A block's range is then a min and max over a box, taken one
  // axis at a time (x, then y, then z): one pass over the voxels and two over much smaller arrays, instead of up to
  // eight block updates per voxel (this runs on the main thread before a volume's first frame). Float32 rounding is
  // monotonic, so keeping the partial results as float32 gives exactly the float32 of the true min and max.
  const last = (b: number, n: number) => Math.min((b + 1) * BLOCK_SIZE, n - 1);
  const normalize = (raw: number) => (Number.isFinite(raw) ? Math.min(1, Math.max(0, (raw - lo) * k)) : 0);
  const integers = !(data instanceof Float32Array || data instanceof Float64Array);
  const rowMin = new Float32Array(bx * ny * nz);
  const rowMax = new Float32Array(bx * ny * nz);
  for (let r = 0, o = 0; r < ny * nz; r++) {
    const base = r * nx;
    for (let a = 0; a < bx; a++, o++) {
      let mn = Infinity;
      let mx = -Infinity;
      const end = last(a, nx);
      if (integers) {
        // Normalizing is monotonic: the extremes of the raw values give the extremes of the normalized ones.
        for (let x = a * BLOCK_SIZE; x <= end; x++) {
          const raw = data[base + x]!;
          if (raw < mn) mn = raw;
          if (raw > mx) mx = raw;
        }
        mn = normalize(mn);
        mx = normalize(mx);
      } else
        for (let x = a * BLOCK_SIZE; x <= end; x++) {
          const v = normalize(data[base + x]!);
          if (v < mn) mn = v;
          if (v > mx) mx = v;
        }
      rowMin[o] = mn;
      rowMax[o] = mx;
    }
  }
  const sliceMin = new Float32Array(bx * by * nz).fill(Infinity);
  const sliceMax = new Float32Array(bx * by * nz).fill(-Infinity);
  for (let z = 0; z < nz; z++)
    for (let b = 0; b < by; b++) {
      const out = bx * (b + by * z);
      for (let y = b * BLOCK_SIZE, end = last(b, ny); y <= end; y++) {
        const from = bx * (y + ny * z);
        for (let a = 0; a < bx; a++) {
          if (rowMin[from + a]! < sliceMin[out + a]!) sliceMin[out + a] = rowMin[from + a]!;
          if (rowMax[from + a]! > sliceMax[out + a]!) sliceMax[out + a] = rowMax[from + a]!;
        }
      }
    }
  const count = bx * by * bz;
  const min = new Float32Array(count).fill(Infinity);
  const max = new Float32Array(count).fill(-Infinity);
  for (let c = 0; c < bz; c++) {
    const out = bx * by * c;
    for (let z = c * BLOCK_SIZE, end = last(c, nz); z <= end; z++) {
      const from = bx * by * z;
      for (let j = 0; j < bx * by; j++) {
        if (sliceMin[from + j]! < min[out + j]!) min[out + j] = sliceMin[from + j]!;
        if (sliceMax[from + j]! > max[out + j]!) max[out + j] = sliceMax[from + j]!;
      }
    }
  }
  return { blocks, min, max };
}

/** 255 where a block may be visible under this transfer table, 0 where it is certainly transparent. */
export function blockOccupancy(ranges: BlockRanges, table: Float32Array, out?: Uint8Array): Uint8Array {
  const size = table.length / 4;
  const visibleBefore = new Int32Array(size + 1);
  for (let i = 0; i < size; i++) visibleBefore[i + 1] = visibleBefore[i]! + (table[i * 4 + 3]! > 0 ? 1 : 0);
  const occ = out ?? new Uint8Array(ranges.min.length);
  for (let j = 0; j < occ.length; j++) {
    const a = Math.max(0, Math.floor(ranges.min[j]! * (size - 1)) - 1);
    const b = Math.min(size - 1, Math.ceil(ranges.max[j]! * (size - 1)) + 1);
    occ[j] = visibleBefore[b + 1]! - visibleBefore[a]! > 0 ? 255 : 0;
  }
  return occ;
}
