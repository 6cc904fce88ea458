// Writes the files the browser tests drop on the study page (e2e/fixtures/): a 12-slice DICOM CT series of a
// phantom (dicom-series/), a gzip NRRD of the same kind of phantom (local-volume.nrrd), and a NRRD cut short
// (broken-truncated.nrrd). Deterministic: rerunning writes the same bytes.
//   node --import tsx packages/volume/scripts/write-e2e-fixtures.ts
import { mkdirSync, rmSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { createVolume, encodeNrrd, type Vec3 } from "../src/index.ts";
import { writeDicomSeries } from "../src/testing/dicom-writer.ts";
import { phantomValues as phantom } from "../src/testing/phantom.ts";

const root = fileURLToPath(new URL("../../../e2e/fixtures/", import.meta.url));

// DICOM: 32x32x12 int16 stored values, CT-style rescale (intercept -1024): air -1000, box 300, sphere 1000.
const dicomDims: Vec3 = [32, 32, 12];
const stored = new Int16Array(phantom(dicomDims, -1000, 300, 1000).map((hu) => hu + 1024));
const series = writeDicomSeries({
  dims: dicomDims,
  pixels: stored,
  pixelSpacing: [0.8, 0.8],
  sliceSpacing: 2.5,
  origin: [-12.8, -12.8, 0],
  intercept: -1024,
  slope: 1,
  seriesUid: "1.2.826.0.1.3680043.10.1137.2.1",
  seriesDescription: "E2E phantom",
});
rmSync(`${root}dicom-series`, { recursive: true, force: true });
mkdirSync(`${root}dicom-series`, { recursive: true });
for (const f of series) writeFileSync(`${root}dicom-series/${f.name}`, f.bytes);

// NRRD: 48^3 uint8, gzip; background 10, box 120, sphere 220.
const nrrdDims: Vec3 = [48, 48, 48];
const volume = createVolume({
  dims: nrrdDims,
  type: "uint8",
  data: new Uint8Array(phantom(nrrdDims, 10, 120, 220)),
  spacing: [1, 1, 1.5],
});
writeFileSync(`${root}local-volume.nrrd`, await encodeNrrd(volume));

// The same kind of volume, raw-encoded and cut to half its data: "need 4096 bytes, the file holds ...".
const small = createVolume({
  dims: [16, 16, 16],
  type: "uint8",
  data: new Uint8Array(phantom([16, 16, 16], 0, 100, 200)),
});
const header = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n\n";
const full = new Uint8Array([...new TextEncoder().encode(header), ...small.data]);
writeFileSync(`${root}broken-truncated.nrrd`, full.subarray(0, header.length + 2048));
console.log(`wrote ${series.length} DICOM slices, local-volume.nrrd and broken-truncated.nrrd to ${root}`);
