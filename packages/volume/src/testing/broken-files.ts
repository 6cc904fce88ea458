// Named broken drops: each a set of files a user might drop and the VolumeError code openVolumeFiles must answer
// with. The unit test (files/broken-files.test.ts) runs them through openVolumeFiles; the browser's import path can
// run the same list to show the same messages. Everything is generated, a few KB in all, and runs in a browser.
import { zipSync } from "fflate";
import type { VolumeErrorCode } from "../errors.ts";
import type { NamedBytes } from "../files/named-bytes.ts";
import { writeDicomSeries, writeDicomSlice } from "./dicom-writer.ts";
import { metaImageFile, niftiFile, nrrdFile, sampleVolume } from "./fixtures.ts";

export interface BrokenDrop {
  /** A stable id, e.g. "nrrd-truncated". */
  id: string;
  /** What is wrong, in words. */
  description: string;
  files: NamedBytes[];
  code: VolumeErrorCode;
  /** A fragment the message must contain (the problem named). */
  says: string;
}

const text = (s: string) => new TextEncoder().encode(s);

export async function brokenVolumeFiles(): Promise<BrokenDrop[]> {
  const v = sampleVolume("int16", [6, 5, 4]);
  const raw = (await nrrdFile(v, { encoding: "raw" })).header;
  const gz = (await nrrdFile(v, { encoding: "gzip" })).header;
  const nii = (await niftiFile(v)).file;
  const badMagic = nii.slice();
  badMagic.set(text("xyz\0"), 344);
  badMagic.set(text("\0\0\0\0"), 0);
  const mhd = await metaImageFile(v, { local: false, dataFile: "v.raw" });
  const slice = (over: Partial<Parameters<typeof writeDicomSlice>[0]>, z = 0) =>
    writeDicomSlice({
      rows: 4,
      columns: 4,
      pixels: new Uint16Array(16),
      position: [0, 0, z],
      orientation: [1, 0, 0, 0, 1, 0],
      ...over,
    });
  const series = writeDicomSeries({ dims: [4, 4, 3], pixels: new Uint16Array(48) });
  const cut = series[1] as NamedBytes;
  let seed = 3;
  const noise = new Uint8Array(4096).map(() => (seed = (seed * 1103515245 + 12345) >>> 0) >>> 24);
  return [
    {
      id: "empty",
      description: "an empty file",
      files: [{ name: "empty.nrrd", bytes: new Uint8Array(0) }],
      code: "truncated",
      says: "is empty",
    },
    {
      id: "unknown-format",
      description: "a file that is no volume",
      files: [{ name: "holiday.jpg", bytes: new Uint8Array([0xff, 0xd8, 0xff, 0xe0, 0, 16]) }],
      code: "unknown_format",
      says: "cannot tell the format",
    },
    {
      id: "nrrd-truncated",
      description: "a raw NRRD cut short: the header promises more bytes than the file holds",
      files: [{ name: "broken-truncated.nrrd", bytes: raw.subarray(0, raw.length - 100) }],
      code: "truncated",
      says: "need 240 bytes, the file holds 140",
    },
    {
      id: "nrrd-gzip-cut",
      description: "a gzip NRRD whose compressed data stops early",
      files: [{ name: "cut.nrrd", bytes: gz.subarray(0, gz.length - 30) }],
      code: "truncated",
      says: "gzip data",
    },
    {
      id: "nrrd-huge-header",
      description: "a tiny NRRD whose header declares a gigabyte",
      files: [
        {
          name: "huge.nrrd",
          bytes: text("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 1000\nencoding: raw\n\n1234"),
        },
      ],
      code: "truncated",
      says: "need 1000000000 bytes, the file holds 4",
    },
    {
      id: "nifti-bad-magic",
      description: "a .nii whose header is not NIfTI-1",
      files: [{ name: "brain.nii", bytes: badMagic }],
      code: "bad_header",
      says: "sizeof_hdr",
    },
    {
      id: "mhd-missing-data",
      description: "a MetaImage header dropped without its data file",
      files: [{ name: "v.mhd", bytes: mhd.header }],
      code: "missing_data_file",
      says: '"v.raw"',
    },
    {
      id: "dicom-jpeg2000",
      description: "a DICOM series compressed as JPEG 2000",
      files: [0, 1].map((z) => ({
        name: `j${z}.dcm`,
        bytes: slice({ transferSyntax: "1.2.840.10008.1.2.4.90" }, z),
      })),
      code: "unsupported",
      says: "JPEG 2000 Image Compression (Lossless Only)",
    },
    {
      id: "dicom-truncated",
      description: "a DICOM slice cut short inside its pixel data",
      files: [
        series[0] as NamedBytes,
        { name: cut.name, bytes: cut.bytes.subarray(0, cut.bytes.length - 10) },
        series[2] as NamedBytes,
      ],
      code: "truncated",
      says: `"${cut.name}"`,
    },
    {
      id: "dicom-colour",
      description: "an RGB DICOM image",
      files: [{ name: "photo.dcm", bytes: slice({ photometric: "RGB", samplesPerPixel: 3 }) }],
      code: "unsupported",
      says: "only grey-scale",
    },
    {
      id: "dicom-mixed-sizes",
      description: "a DICOM series whose slices differ in size",
      files: [
        { name: "a.dcm", bytes: slice({}, 0) },
        { name: "b.dcm", bytes: slice({ rows: 5, pixels: new Uint16Array(20) }, 1) },
      ],
      code: "bad_header",
      says: "all images of a series need the same size",
    },
    {
      id: "zip-over-budget",
      description: "a zip that declares more than the 2 KB budget this case runs with (pass maxZipBytes: 2048)",
      files: [{ name: "big.zip", bytes: zipSync({ "a.raw": noise }, { level: 0 }) }],
      code: "too_large",
      says: "nothing was unpacked",
    },
    {
      id: "two-volumes",
      description: "two volumes dropped together",
      files: [
        { name: "a.nrrd", bytes: raw },
        { name: "b.nii", bytes: nii },
      ],
      code: "bad_option",
      says: "open one at a time",
    },
  ];
}
