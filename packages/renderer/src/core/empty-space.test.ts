import type { TransferFunction } from "@volumevisual/quiz-schema";
import { createVolume, type Volume } from "@volumevisual/volume";
import { describe, expect, it } from "vitest";
import { normalizeVoxels, trilinear } from "../reference/voxels.ts";
import { syntheticVolume } from "../synthetic/volumes.ts";
import { BLOCK_SIZE, blockOccupancy, blockRanges } from "./empty-space.ts";
import { buildTransferTable, lookupTransfer } from "./transfer-table.ts";

describe("empty-space skipping", () => {
  const volume = syntheticVolume("marschner-lobb", { size: [29, 20, 41] });
  const ranges = blockRanges(volume);

  it("counts ceil((dims - 1) / BLOCK_SIZE) blocks per axis", () => {
    expect(ranges.blocks).toEqual([Math.ceil(28 / BLOCK_SIZE), Math.ceil(19 / BLOCK_SIZE), Math.ceil(40 / BLOCK_SIZE)]);
  });

  it("only marks blocks empty where every trilinear sample is fully transparent", () => {
    const tf: TransferFunction = {
      colorNodes: [{ value: 0, color: "#ffffff" }],
      opacityNodes: [
        { value: 0.7, opacity: 0 },
        { value: 0.75, opacity: 0.4 },
      ],
    };
    const table = buildTransferTable(tf, 1);
    const occ = blockOccupancy(ranges, table);
    const empty = occ.filter((o) => o === 0).length;
    expect(empty).toBeGreaterThan(0);
    expect(empty).toBeLessThan(occ.length);
    const voxels = normalizeVoxels(volume);
    const out = new Float64Array(4);
    const [bx, by] = ranges.blocks;
    // Random samples anywhere in the volume: in an empty block they must be transparent.
    let seed = 1;
    const rand = () => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
    for (let i = 0; i < 20000; i++) {
      const p = [rand() * 28, rand() * 19, rand() * 40] as const;
      const b = p.map((c) => Math.floor(c / BLOCK_SIZE));
      const j = b[0]! + bx * (b[1]! + by * b[2]!);
      if (occ[j] === 0) expect(lookupTransfer(table, trilinear(voxels, ...p), out)[3]).toBe(0);
    }
  });

  it("marks everything visible when nothing is transparent, nothing when everything is", () => {
    const all = blockOccupancy(
      ranges,
      buildTransferTable(
        { colorNodes: [{ value: 0, color: "#000000" }], opacityNodes: [{ value: 0, opacity: 0.1 }] },
        1,
      ),
    );
    expect(all.every((o) => o === 255)).toBe(true);
    const none = blockOccupancy(
      ranges,
      buildTransferTable({ colorNodes: [{ value: 0, color: "#000000" }], opacityNodes: [{ value: 0, opacity: 0 }] }, 1),
    );
    expect(none.every((o) => o === 0)).toBe(true);
  });
});

/** The rule blockRanges implements, one voxel at a time: every block the voxel's samples reach gets its value. */
function blockRangesByVoxel(volume: Volume) {
  const [nx, ny, nz] = volume.dims;
  const nb = (n: number) => Math.max(1, Math.ceil((n - 1) / BLOCK_SIZE));
  const [bx, by, bz] = [nb(nx), nb(ny), nb(nz)];
  const min = new Float32Array(bx * by * bz).fill(Infinity);
  const max = new Float32Array(bx * by * bz).fill(-Infinity);
  const [lo, hi] = volume.range;
  const k = hi > lo ? 1 / (hi - lo) : 0;
  const owners = (i: number, n: number): [number, number] => {
    const b = Math.floor(i / BLOCK_SIZE);
    if (b >= n) return [n - 1, n - 1];
    return i % BLOCK_SIZE === 0 && i > 0 ? [b - 1, b] : [b, b];
  };
  let i = 0;
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++) {
        const raw = volume.data[i++]!;
        const v = Number.isFinite(raw) ? Math.min(1, Math.max(0, (raw - lo) * k)) : 0;
        const [x0, x1] = owners(x, bx);
        const [y0, y1] = owners(y, by);
        const [z0, z1] = owners(z, bz);
        for (let c = z0; c <= z1; c++)
          for (let b = y0; b <= y1; b++)
            for (let a = x0; a <= x1; a++) {
              const j = a + bx * (b + by * c);
              if (v < min[j]!) min[j] = v;
              if (v > max[j]!) max[j] = v;
            }
      }
  return { blocks: [bx, by, bz], min, max };
}

describe("blockRanges", () => {
  it.each([
    ["marschner-lobb 29 x 20 x 41 (float32)", syntheticVolume("marschner-lobb", { size: [29, 20, 41] })],
    // 17 and 33 samples: the last sample sits on a block boundary (it belongs to the last block alone).
    ["sphere 17 x 33 x 9 (uint8)", syntheticVolume("sphere", { size: [17, 33, 9], type: "uint8" })],
    ["one sample thick (1 x 12 x 5)", syntheticVolume("sphere", { size: [1, 12, 5], type: "uint8" })],
  ])("gives every block the same range as the voxel-by-voxel rule: %s", (_name, volume) => {
    expect(blockRanges(volume)).toEqual(blockRangesByVoxel(volume));
  });

  it("counts a non-finite sample as the lowest value and clamps values outside the range", () => {
    const data = new Float32Array(10 * 3 * 2).map((_, i) => i);
    data[0] = Number.NaN;
    data[59] = Number.POSITIVE_INFINITY;
    // A declared range narrower than the data: values outside it clamp to 0 and 1.
    const volume = createVolume({ dims: [10, 3, 2], data, type: "float32", range: [10, 50] });
    const ranges = blockRanges(volume);
    expect(ranges).toEqual(blockRangesByVoxel(volume));
    expect(ranges.blocks).toEqual([2, 1, 1]);
    expect(Array.from(ranges.min)).toEqual([0, 0]);
    expect(Array.from(ranges.max)).toEqual([1, 1]);
  });
});
