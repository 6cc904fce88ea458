// openVolumeFiles on what users drop: single files, header + data pairs in folders, DICOM folders and zips, raw
// dumps with and without a layout, and the mistakes (two volumes at once, a missing data file, a zip bomb).
import { strToU8, zipSync } from "fflate";
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { writeDicomSeries, writeDicomSlice } from "../testing/dicom-writer.ts";
import { metaImageFile, niftiFile, nrrdFile, sampleVolume, voxelBytes } from "../testing/fixtures.ts";
import { createVolume } from "../volume.ts";
import type { NamedBytes } from "./named-bytes.ts";
import { openVolumeFiles, type OpenedVolumeFiles } from "./open-files.ts";

const v = sampleVolume("int16", [6, 5, 4]);

function volumeOf(r: OpenedVolumeFiles) {
  if (r.kind !== "volume") throw new Error(`expected a volume, got ${r.kind}`);
  return r;
}

async function failure(files: NamedBytes[], options = {}) {
  try {
    await openVolumeFiles(files, options);
  } catch (err) {
    if (err instanceof VolumeError) return { code: err.code, message: err.message };
    throw err;
  }
  throw new Error("expected a VolumeError");
}

describe("openVolumeFiles", () => {
  it("opens one NRRD file", async () => {
    const { header } = await nrrdFile(v, { encoding: "gzip" });
    const r = volumeOf(await openVolumeFiles([{ name: "ct.nrrd", bytes: header }]));
    expect(r.format).toBe("nrrd");
    expect(Array.from(r.volume.data)).toEqual(Array.from(v.data));
    expect(r.used).toEqual(["ct.nrrd"]);
    expect(r.notes).toEqual([]);
  });

  it("pairs a detached NRRD header with the data file it names, in a dropped folder", async () => {
    const { header, data } = await nrrdFile(v, { encoding: "gzip", detached: "ct.raw.gz" });
    const r = volumeOf(
      await openVolumeFiles([
        { name: "case/notes.txt", bytes: strToU8("hello") },
        { name: "case/ct.raw.gz", bytes: data },
        { name: "case/ct.nhdr", bytes: header },
      ]),
    );
    expect(r.format).toBe("nrrd");
    expect(Array.from(r.volume.data)).toEqual(Array.from(v.data));
    expect(r.used).toEqual(["case/ct.nhdr", "case/ct.raw.gz"]);
    expect(r.notes).toEqual(['ignored 1 other file: "case/notes.txt"']);
  });

  it("pairs .mhd with .zraw and .hdr with .img, and says which data file is missing", async () => {
    const mhd = await metaImageFile(v, { local: false, compressed: true, dataFile: "v.zraw" });
    const r = volumeOf(
      await openVolumeFiles([
        { name: "v.zraw", bytes: mhd.data },
        { name: "v.mhd", bytes: mhd.header },
      ]),
    );
    expect(r.format).toBe("metaimage");
    expect(Array.from(r.volume.data)).toEqual(Array.from(v.data));
    const pair = await niftiFile(v, { pair: true });
    const n = volumeOf(
      await openVolumeFiles([
        { name: "brain.img", bytes: pair.img as Uint8Array },
        { name: "brain.hdr", bytes: pair.file },
      ]),
    );
    expect(n.format).toBe("nifti");
    expect(Array.from(n.volume.data)).toEqual(Array.from(v.data));
    expect(await failure([{ name: "v.mhd", bytes: mhd.header }])).toEqual({
      code: "missing_data_file",
      message:
        'MetaImage: could not read the data file "v.zraw" (it is not among the dropped files ("v.mhd"); drop it together with "v.mhd")',
    });
  });

  it("reads a zipped DICOM folder, skipping archive clutter and the DICOMDIR-free extras", async () => {
    const pixels = new Uint16Array(4 * 3 * 5).map((_, i) => i * 3);
    const series = writeDicomSeries({ dims: [4, 3, 5], pixels, pixelSpacing: [0.8, 0.6], sliceSpacing: 2 });
    const entries: Record<string, Uint8Array> = {
      "__MACOSX/._IM0001.dcm": new Uint8Array(10),
      "study/.DS_Store": new Uint8Array(4),
    };
    for (const f of [...series].reverse()) entries[`study/${f.name}`] = f.bytes;
    const zip = zipSync(entries);
    const r = volumeOf(await openVolumeFiles([{ name: "study.zip", bytes: zip }]));
    expect(r.format).toBe("dicom");
    expect(r.volume.dims).toEqual([4, 3, 5]);
    expect(r.volume.spacing).toEqual([0.6, 0.8, 2]);
    expect(Array.from(r.volume.data)).toEqual(Array.from(pixels));
    expect(r.notes).toEqual(['unpacked 5 files from "study.zip"']);
  });

  it("skips a DICOMDIR and a non-DICOM file in a dropped DICOM folder, saying so", async () => {
    const series = writeDicomSeries({ dims: [2, 2, 3], pixels: new Uint8Array(12).map((_, i) => i) });
    const dicomdir = writeDicomSlice({
      rows: 1,
      columns: 1,
      pixels: new Uint8Array(1),
      noPixelData: true,
      sopClassUid: "1.2.840.10008.1.3.10",
    });
    const r = volumeOf(
      await openVolumeFiles([
        { name: "cd/DICOMDIR", bytes: dicomdir },
        { name: "cd/README.TXT", bytes: strToU8("Burned by a PACS") },
        ...series.map((f) => ({ name: `cd/IMAGES/${f.name}`, bytes: f.bytes })),
      ]),
    );
    expect(Array.from(r.volume.data)).toEqual(Array.from({ length: 12 }, (_, i) => i));
    expect(r.notes).toEqual([
      'skipped "cd/DICOMDIR" (a DICOMDIR (an index of the other files))',
      'ignored 1 other file: "cd/README.TXT"',
    ]);
  });

  it("refuses a zip whose entries declare more than the budget before inflating any", async () => {
    let seed = 1;
    const noise = new Uint8Array(1 << 20).map(() => (seed = (seed * 1103515245 + 12345) >>> 0) >>> 24);
    const zip = zipSync({ "a.raw": noise, "b.raw": noise }, { level: 0 });
    expect(await failure([{ name: "bomb.zip", bytes: zip }], { maxZipBytes: 1.5 * (1 << 20) })).toEqual({
      code: "too_large",
      message: `zip: "bomb.zip" unpacks to ${2 << 20} bytes, more than the limit of ${1.5 * (1 << 20)}: nothing was unpacked`,
    });
  });

  it("refuses a zip entry that claims more bytes than deflate can produce", async () => {
    const zip = zipSync({ "a.raw": new Uint8Array(1000) });
    // Patch the central directory's uncompressed size (offset 24 of the 0x02014b50 record) to 1 GB.
    const view = new DataView(zip.buffer);
    let at = zip.length - 22;
    while (view.getUint32(at, true) !== 0x02014b50) at--;
    view.setUint32(at + 24, 1_000_000_000, true);
    const r = await failure([{ name: "lie.zip", bytes: zip }]);
    expect(r).toEqual({
      code: "bad_header",
      message:
        'zip: "lie.zip" is not a readable zip archive, or an entry claims more bytes than it can hold (invalid zip data)',
    });
  });

  it("asks for a raw layout with guesses, and reads it once given", async () => {
    const cube = createVolume({ dims: [16, 16, 16], type: "uint8", data: new Uint8Array(4096).map((_, i) => i % 251) });
    const bytes = voxelBytes(cube);
    const ask = await openVolumeFiles([{ name: "scan.raw", bytes }]);
    expect(ask.kind).toBe("needs_raw_parameters");
    if (ask.kind !== "needs_raw_parameters") return;
    expect(ask.byteLength).toBe(4096);
    expect(ask.guesses[0]).toEqual({
      dims: [16, 16, 16],
      type: "uint8",
      endian: "little",
      spacing: [1, 1, 1],
      headerBytes: 0,
      reason: "a 16³ cube, uint8",
    });
    const g = ask.guesses[0] as (typeof ask.guesses)[number];
    const r = volumeOf(await openVolumeFiles([{ name: "scan.raw", bytes }], { dims: g.dims, type: g.type }));
    expect(Array.from(r.volume.data)).toEqual(Array.from(cube.data));
    // A name that gives the layout is read at once.
    const named = volumeOf(await openVolumeFiles([{ name: "scan_16x16x16_uint8.raw", bytes }]));
    expect(named.volume.dims).toEqual([16, 16, 16]);
    // One that does not fit the size is questioned, with the reason.
    const wrong = await openVolumeFiles([{ name: "scan_16x16x17_uint8.raw", bytes }]);
    expect(wrong.kind).toBe("needs_raw_parameters");
    expect(wrong.notes).toEqual(["the name says 16x16x17 of uint8 (4352 bytes), the file holds 4096"]);
  });

  it("refuses two volumes at once, unknown files and empty files with what to do", async () => {
    const { header } = await nrrdFile(v, { encoding: "raw" });
    const nii = (await niftiFile(v)).file;
    expect(
      await failure([
        { name: "a.nrrd", bytes: header },
        { name: "b.nii", bytes: nii },
      ]),
    ).toEqual({
      code: "bad_option",
      message: 'volume: several volumes were dropped together ("a.nrrd", "b.nii"): open one at a time',
    });
    expect((await failure([{ name: "photo.jpg", bytes: new Uint8Array([0xff, 0xd8, 0xff, 0xe0]) }])).code).toBe(
      "unknown_format",
    );
    expect(await failure([{ name: "x.nrrd", bytes: new Uint8Array(0) }])).toEqual({
      code: "truncated",
      message: 'volume: "x.nrrd" is empty (0 bytes)',
    });
    expect(
      await failure([
        { name: "a.raw", bytes: new Uint8Array(8) },
        { name: "b.raw", bytes: new Uint8Array(8) },
      ]),
    ).toEqual({
      code: "bad_option",
      message:
        'volume: "a.raw", "b.raw" have no header: open one headerless file at a time, or drop its header (.nhdr, .mhd) with it',
    });
  });
});
