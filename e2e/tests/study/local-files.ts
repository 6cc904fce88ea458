// Volumes the local-volume specs generate at test time (never committed: the downsample one is 2 MB): the phantom
// of packages/volume/src/testing/phantom.ts (a sphere and a box in a background) as 16-bit voxels, written as a
// headerless raw file in either byte order, or as an NRRD with attached raw data.

import { phantomValues } from "@volumevisual/volume/testing";

export { phantomValues };
export type Dims = readonly [number, number, number];

/** The values as uint16 samples in the given byte order, no header. */
export function rawUint16(values: readonly number[], endian: "little" | "big"): Buffer {
  const out = Buffer.alloc(values.length * 2);
  values.forEach((v, i) => (endian === "little" ? out.writeUInt16LE(v, 2 * i) : out.writeUInt16BE(v, 2 * i)));
  return out;
}

/** A uint16 little-endian NRRD with its raw data attached. */
export function nrrdUint16(dims: Dims, spacing: Dims, values: readonly number[]): Buffer {
  const header = [
    "NRRD0004",
    "type: uint16",
    "dimension: 3",
    `sizes: ${dims.join(" ")}`,
    `spacings: ${spacing.join(" ")}`,
    "endian: little",
    "encoding: raw",
    "",
    "",
  ].join("\n");
  return Buffer.concat([Buffer.from(header, "latin1"), rawUint16(values, "little")]);
}
