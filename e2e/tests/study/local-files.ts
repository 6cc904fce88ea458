// Volumes the local-volume specs generate at test time (never committed: the downsample one is 2 MB): the phantom
// of packages/volume/scripts/write-e2e-fixtures.ts (a sphere and a box in a background) as 16-bit voxels, written
// as a headerless raw file in either byte order, or as an NRRD with attached raw data.

export type Dims = readonly [number, number, number];

/** Background `low`, box `mid`, sphere `high`, x fastest. */
export function phantomValues(dims: Dims, low: number, mid: number, high: number): number[] {
  const [nx, ny, nz] = dims;
  const out: number[] = [];
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++) {
        const u = [(x + 0.5) / nx, (y + 0.5) / ny, (z + 0.5) / nz] as const;
        const sphere = Math.hypot(u[0] - 0.35, u[1] - 0.5, u[2] - 0.5) < 0.25;
        const box = u[0] > 0.6 && u[0] < 0.9 && u[1] > 0.2 && u[1] < 0.8 && u[2] > 0.25 && u[2] < 0.75;
        out.push(sphere ? high : box ? mid : low);
      }
  return out;
}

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
