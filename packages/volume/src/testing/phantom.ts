// The phantom of the browser tests' volumes: a sphere and a box in a background, so a test can say which voxels
// belong to which object (the DICOM series and NRRD of e2e/fixtures/, and the volumes e2e specs make at test time).

/** Background `low`, box `mid`, sphere `high`, sampled at voxel centres on `dims`, x fastest. */
export function phantomValues(
  dims: readonly [number, number, number],
  low: number,
  mid: number,
  high: number,
): number[] {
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
