// DICOM series written by dcmjs (an independent, maintained Part 10 writer) and by the test writer, read back
// voxel for voxel: order from positions on the slice normal, rescale applied, spacing from the headers.
import * as dcmjs from "dcmjs";
import { describe, expect, it } from "vitest";
import { VolumeError } from "../errors.ts";
import { writeDicomSeries, writeDicomSlice } from "../testing/dicom-writer.ts";
import type { NamedBytes } from "../files/named-bytes.ts";
import { importDicomSeries, readDicomSeries } from "./import-series.ts";

const { DicomDict, DicomMetaDictionary } = dcmjs.data;

interface SliceInit {
  rows: number;
  columns: number;
  pixels: Int16Array | Uint16Array | Uint8Array;
  position?: number[];
  orientation?: number[];
  pixelSpacing?: number[];
  instanceNumber?: number;
  slope?: number;
  intercept?: number;
  seriesUid?: string;
  transferSyntax?: string;
}

/** One slice written by dcmjs. */
function dcmjsSlice(s: SliceInit): Uint8Array {
  const signed = s.pixels instanceof Int16Array;
  const bits = s.pixels.BYTES_PER_ELEMENT * 8;
  const sop = `1.2.3.4.${s.instanceNumber ?? 0}`;
  const meta = {
    FileMetaInformationVersion: new Uint8Array([0, 1]).buffer,
    MediaStorageSOPClassUID: "1.2.840.10008.5.1.4.1.1.2",
    MediaStorageSOPInstanceUID: sop,
    TransferSyntaxUID: s.transferSyntax ?? "1.2.840.10008.1.2.1",
    ImplementationClassUID: "1.2.3.4",
  };
  const dict = new DicomDict(DicomMetaDictionary.denaturalizeDataset(meta));
  const dataset: Record<string, unknown> = {
    SOPClassUID: "1.2.840.10008.5.1.4.1.1.2",
    SOPInstanceUID: sop,
    Modality: "CT",
    SeriesInstanceUID: s.seriesUid ?? "9.8.7",
    Rows: s.rows,
    Columns: s.columns,
    BitsAllocated: bits,
    BitsStored: bits,
    HighBit: bits - 1,
    PixelRepresentation: signed ? 1 : 0,
    SamplesPerPixel: 1,
    PhotometricInterpretation: "MONOCHROME2",
    PixelData: [s.pixels.slice().buffer],
    _vrMap: { PixelData: bits === 8 ? "OB" : "OW" },
  };
  if (s.position) dataset.ImagePositionPatient = s.position;
  if (s.orientation) dataset.ImageOrientationPatient = s.orientation;
  if (s.pixelSpacing) dataset.PixelSpacing = s.pixelSpacing;
  if (s.instanceNumber !== undefined) dataset.InstanceNumber = s.instanceNumber;
  if (s.slope !== undefined) dataset.RescaleSlope = String(s.slope);
  if (s.intercept !== undefined) dataset.RescaleIntercept = String(s.intercept);
  dict.dict = DicomMetaDictionary.denaturalizeDataset(dataset);
  return new Uint8Array(dict.write());
}

function shuffled<T>(items: T[], seed = 7): T[] {
  const out = [...items];
  let s = seed;
  for (let i = out.length - 1; i > 0; i--) {
    s = (s * 1103515245 + 12345) & 0x7fffffff;
    const j = s % (i + 1);
    [out[i], out[j]] = [out[j] as T, out[i] as T];
  }
  return out;
}

// 5 columns x 4 rows x 6 slices; the stored value encodes its own (x, y, z), so any misplacement shows.
const NX = 5;
const NY = 4;
const NZ = 6;
const stored = (x: number, y: number, z: number) => x + 10 * y + 100 * z - 250;

/** A series along an oblique (gantry-free) orientation: rows along (cos 30, sin 30, 0), columns along +z. */
function obliqueSeries(opts: { slope?: number; intercept?: number; instanceNumbers?: (z: number) => number }) {
  const c = Math.cos(Math.PI / 6);
  const s = Math.sin(Math.PI / 6);
  const orientation = [c, s, 0, 0, 0, 1];
  const normal = [s, -c, 0]; // row x column
  const origin = [12.5, -3, 40];
  const step = 1.3;
  const files: NamedBytes[] = [];
  for (let z = 0; z < NZ; z++) {
    const pixels = new Int16Array(NX * NY);
    for (let y = 0; y < NY; y++) for (let x = 0; x < NX; x++) pixels[x + NX * y] = stored(x, y, z);
    files.push({
      name: `slice-${z}.dcm`,
      bytes: dcmjsSlice({
        rows: NY,
        columns: NX,
        pixels,
        position: origin.map((v, i) => v + z * step * (normal[i] as number)),
        orientation,
        pixelSpacing: [0.7, 0.45],
        instanceNumber: opts.instanceNumbers ? opts.instanceNumbers(z) : z + 1,
        ...(opts.slope !== undefined ? { slope: opts.slope } : {}),
        ...(opts.intercept !== undefined ? { intercept: opts.intercept } : {}),
      }),
    });
  }
  return { files, origin };
}

describe("importDicomSeries", () => {
  it("orders shuffled oblique slices by position, applies slope and intercept, and takes the spacing", () => {
    // InstanceNumbers run backwards, so ordering by them would put every slice in the wrong place.
    const { files, origin } = obliqueSeries({ slope: 2, intercept: -1024, instanceNumbers: (z) => NZ - z });
    const result = readDicomSeries(shuffled(files));
    const v = result.volume;
    expect(v.dims).toEqual([NX, NY, NZ]);
    expect(v.type).toBe("int16");
    expect(v.spacing[0]).toBeCloseTo(0.45, 9);
    expect(v.spacing[1]).toBeCloseTo(0.7, 9);
    expect(v.spacing[2]).toBeCloseTo(1.3, 6);
    expect(v.origin).toEqual(origin);
    for (let z = 0; z < NZ; z++)
      for (let y = 0; y < NY; y++)
        for (let x = 0; x < NX; x++) expect(v.data[x + NX * (y + NY * z)]).toBe(stored(x, y, z) * 2 - 1024);
    expect(v.range).toEqual([stored(0, 0, 0) * 2 - 1024, stored(4, 3, 5) * 2 - 1024]);
    expect(result.notes).toEqual(["the slices are oblique: the volume is shown in its own row, column and slice axes"]);
  });

  it("makes a fractional rescale float32, exactly", () => {
    const { files } = obliqueSeries({ slope: 0.5, intercept: 0.25 });
    const v = importDicomSeries(files);
    expect(v.type).toBe("float32");
    expect(v.data[3 + NX * (2 + NY * 4)]).toBe(stored(3, 2, 4) * 0.5 + 0.25);
    expect(v.data[0]).toBe(stored(0, 0, 0) * 0.5 + 0.25);
  });

  it("falls back to InstanceNumber, with a note, when positions are missing", () => {
    const files = shuffled(
      [0, 1, 2].map(
        (z) =>
          ({
            name: `f${z}.dcm`,
            bytes: dcmjsSlice({
              rows: 2,
              columns: 2,
              pixels: new Uint16Array([z, z, z, 7]),
              instanceNumber: 10 + z,
              pixelSpacing: [1, 1],
            }),
          }) satisfies NamedBytes,
      ),
    );
    const result = readDicomSeries(files);
    expect(Array.from(result.volume.data)).toEqual([0, 0, 0, 7, 1, 1, 1, 7, 2, 2, 2, 7]);
    expect(result.volume.type).toBe("int16");
    expect(result.notes).toEqual([
      "no ImagePositionPatient: slices are ordered by InstanceNumber, which may not follow the anatomy",
      "no slice spacing in the headers: 1 is used",
    ]);
  });

  it("reads the largest of several series and names the one it ignored", () => {
    const big = writeDicomSeries({
      dims: [3, 3, 4],
      pixels: new Uint8Array(36).map((_, i) => i),
      seriesUid: "1.1",
      seriesDescription: "Axial",
    });
    const scout = writeDicomSeries({
      dims: [3, 3, 2],
      pixels: new Uint8Array(18),
      seriesUid: "2.2",
      seriesDescription: "Scout",
      namePrefix: "S",
    });
    const result = readDicomSeries([...scout, ...big]);
    expect(result.series).toEqual({ uid: "1.1", description: "Axial", modality: "CT", images: 4 });
    expect(result.volume.type).toBe("uint8");
    expect(Array.from(result.volume.data)).toEqual(Array.from({ length: 36 }, (_, i) => i));
    expect(result.ignoredSeries).toEqual([{ uid: "2.2", description: "Scout", modality: "CT", images: 2 }]);
    expect(result.notes[0]).toBe('read CT "Axial" (4 images, 1.1); ignored 1 other series: CT "Scout" (2 images, 2.2)');
    expect(readDicomSeries([...scout, ...big], { seriesUid: "2.2" }).volume.dims).toEqual([3, 3, 2]);
  });

  it("reads big-endian files and files from the test writer the same as dcmjs's", () => {
    const pixels = new Int16Array([-5, 300, 7, -32768, 32767, 0, 1, 2]);
    const files = [0, 1].map((z) => ({
      name: `b${z}.dcm`,
      bytes: writeDicomSlice({
        rows: 2,
        columns: 2,
        pixels: pixels.subarray(4 * z, 4 * z + 4),
        position: [0, 0, z * 2.5],
        orientation: [1, 0, 0, 0, 1, 0],
        pixelSpacing: [0.5, 0.5],
        transferSyntax: "1.2.840.10008.1.2.2",
      }),
    }));
    const v = importDicomSeries(files.reverse());
    expect(Array.from(v.data)).toEqual(Array.from(pixels));
    expect(v.spacing).toEqual([0.5, 0.5, 2.5]);
  });

  it("decodes RLE Lossless 16-bit frames, runs and literals alike", () => {
    // Runs of equal values (repeat runs) and a ramp (literal runs), signed, across both bytes.
    const planes = [0, 1, 2].map((z) => new Int16Array(40).map((_, i) => (i < 20 ? -300 * (z + 1) : i * 97 - z)));
    const files = planes.map((pixels, z) => ({
      name: `rle${z}.dcm`,
      bytes: writeDicomSlice({
        rows: 5,
        columns: 8,
        pixels,
        position: [0, 0, z * 1.5],
        orientation: [1, 0, 0, 0, 1, 0],
        intercept: 3,
        transferSyntax: "1.2.840.10008.1.2.5",
      }),
    }));
    const v = importDicomSeries(shuffled(files));
    expect(Array.from(v.data)).toEqual(planes.flatMap((p) => Array.from(p, (x) => x + 3)));
    expect(v.spacing).toEqual([1, 1, 1.5]);
  });

  it("masks BitsStored and sign-extends 12-bit signed pixels", () => {
    // 0xF800 with 12 bits stored is 0x800, the smallest 12-bit value (-2048); 0x1005 is 5.
    const files = [0, 1].map((z) => ({
      name: `m${z}.dcm`,
      bytes: writeDicomSlice({
        rows: 1,
        columns: 2,
        pixels: new Int16Array([0xf800 - 0x10000, 0x1005]),
        bitsStored: 12,
        position: [0, 0, z],
        orientation: [1, 0, 0, 0, 1, 0],
      }),
    }));
    expect(Array.from(importDicomSeries(files).data)).toEqual([-2048, 5, -2048, 5]);
  });
});

describe("multi-frame files", () => {
  function multiFrame(perFrame: boolean): Uint8Array {
    const meta = {
      FileMetaInformationVersion: new Uint8Array([0, 1]).buffer,
      MediaStorageSOPClassUID: "1.2.840.10008.5.1.4.1.1.2.1",
      MediaStorageSOPInstanceUID: "1.2.3.9",
      TransferSyntaxUID: "1.2.840.10008.1.2.1",
      ImplementationClassUID: "1.2.3.4",
    };
    const dict = new DicomDict(DicomMetaDictionary.denaturalizeDataset(meta));
    // Frames 0, 1, 2 hold the values 0, 1, 2; their positions put them in the order 1, 2, 0 along z.
    const pixels = new Uint16Array([0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2]);
    const z = [4, 0, 2];
    const dataset: Record<string, unknown> = {
      SOPClassUID: "1.2.840.10008.5.1.4.1.1.2.1",
      SOPInstanceUID: "1.2.3.9",
      Modality: "CT",
      SeriesInstanceUID: "5.5",
      Rows: 2,
      Columns: 2,
      NumberOfFrames: "3",
      BitsAllocated: 16,
      BitsStored: 16,
      HighBit: 15,
      PixelRepresentation: 0,
      SamplesPerPixel: 1,
      PhotometricInterpretation: "MONOCHROME2",
      SharedFunctionalGroupsSequence: [
        {
          PixelMeasuresSequence: [{ PixelSpacing: [0.5, 0.6], SliceThickness: "3" }],
          PlaneOrientationSequence: [{ ImageOrientationPatient: [1, 0, 0, 0, 1, 0] }],
          PixelValueTransformationSequence: [{ RescaleSlope: "1", RescaleIntercept: "-10" }],
        },
      ],
      PixelData: [pixels.buffer],
      _vrMap: { PixelData: "OW" },
    };
    if (perFrame)
      dataset.PerFrameFunctionalGroupsSequence = z.map((zz) => ({
        PlanePositionSequence: [{ ImagePositionPatient: [0, 0, zz] }],
      }));
    dict.dict = DicomMetaDictionary.denaturalizeDataset(dataset);
    return new Uint8Array(dict.write());
  }

  it("orders the frames of an enhanced multi-frame file by their per-frame positions", () => {
    const r = readDicomSeries([{ name: "enhanced.dcm", bytes: multiFrame(true) }]);
    expect(r.volume.dims).toEqual([2, 2, 3]);
    expect(Array.from(r.volume.data)).toEqual([-9, -9, -9, -9, -8, -8, -8, -8, -10, -10, -10, -10]);
    expect(r.volume.spacing).toEqual([0.6, 0.5, 2]);
    expect(r.volume.origin).toEqual([0, 0, 0]);
    expect(r.notes).toEqual([]);
  });

  it("keeps the stored frame order without positions, spacing from SliceThickness", () => {
    const r = readDicomSeries([{ name: "frames.dcm", bytes: multiFrame(false) }]);
    expect(Array.from(r.volume.data)).toEqual([-10, -10, -10, -10, -9, -9, -9, -9, -8, -8, -8, -8]);
    expect(r.volume.spacing).toEqual([0.6, 0.5, 3]);
    expect(r.notes).toEqual([
      "the frames carry no ImagePositionPatient: they are kept in the order the file stores them",
      "slice spacing 3 from SliceThickness",
    ]);
  });
});

describe("importDicomSeries errors", () => {
  const slice = (over: Partial<Parameters<typeof writeDicomSlice>[0]> = {}, z = 0) =>
    writeDicomSlice({
      rows: 2,
      columns: 2,
      pixels: new Uint16Array(4),
      position: [0, 0, z],
      orientation: [1, 0, 0, 0, 1, 0],
      ...over,
    });
  const fail = (files: NamedBytes[]) => {
    try {
      importDicomSeries(files);
    } catch (err) {
      if (err instanceof VolumeError) return { code: err.code, message: err.message };
      throw err;
    }
    throw new Error("expected a VolumeError");
  };

  it("names the compressed transfer syntax it does not decode", () => {
    const jpeg2000 = dcmjsSlice({
      rows: 2,
      columns: 2,
      pixels: new Uint16Array(4),
      transferSyntax: "1.2.840.10008.1.2.4.91",
    });
    expect(fail([{ name: "ct-001.dcm", bytes: jpeg2000 }])).toEqual({
      code: "unsupported",
      message:
        'DICOM: "ct-001.dcm" stores its pixels compressed as JPEG 2000 Image Compression (1.2.840.10008.1.2.4.91), ' +
        'which this importer does not decode: convert the series to uncompressed DICOM (for example with "gdcmconv --raw" or "dcmdjpeg") and drop it again',
    });
    const jpegLs = slice({ transferSyntax: "1.2.840.10008.1.2.4.80" });
    expect(fail([{ name: "r.dcm", bytes: jpegLs }]).message).toContain("JPEG-LS Lossless (1.2.840.10008.1.2.4.80)");
  });

  it("refuses images of different sizes in one series, naming the file", () => {
    const files = [
      { name: "a.dcm", bytes: slice({}, 0) },
      { name: "b.dcm", bytes: slice({ rows: 3, pixels: new Uint16Array(6) }, 1) },
    ];
    expect(fail(files)).toEqual({
      code: "bad_header",
      message: 'DICOM: "b.dcm" is 2x3, "a.dcm" of the same series 2x2: all images of a series need the same size',
    });
  });

  it("refuses colour images and images without pixel data", () => {
    expect(fail([{ name: "rgb.dcm", bytes: slice({ photometric: "RGB", samplesPerPixel: 3 }) }])).toEqual({
      code: "unsupported",
      message:
        'DICOM: "rgb.dcm" has PhotometricInterpretation RGB with 3 sample(s) per pixel; only grey-scale (MONOCHROME) images make a volume',
    });
    expect(
      fail([
        { name: "a.dcm", bytes: slice({}, 0) },
        { name: "empty.dcm", bytes: slice({ noPixelData: true }, 1) },
      ]),
    ).toEqual({
      code: "bad_header",
      message: 'DICOM: "empty.dcm" has image attributes but no pixel data',
    });
  });

  it("refuses pixel data shorter than Rows x Columns before allocating", () => {
    const bytes = slice({ rows: 300, columns: 300, pixels: new Uint16Array(4) });
    expect(fail([{ name: "short.dcm", bytes }])).toEqual({
      code: "truncated",
      message: 'DICOM: "short.dcm": 1 frame(s) of 300x300 at 16 bits need 180000 bytes of pixel data, the file holds 8',
    });
  });

  it("says a cut-short file is cut short", () => {
    const bytes = slice();
    const r = fail([{ name: "cut.dcm", bytes: bytes.subarray(0, bytes.length - 3) }]);
    expect(r.code).toBe("truncated");
    expect(r.message).toBe('DICOM: "cut.dcm" is cut short (buffer overrun)');
  });

  it("refuses a series with a slice left out, naming its neighbours, and keeps a slightly uneven one", () => {
    const at = (zs: number[]) => zs.map((z) => ({ name: `z${z}.dcm`, bytes: slice({}, z) }));
    expect(fail(at([0, 2, 6, 8]))).toEqual({
      code: "truncated",
      message:
        'DICOM: a slice is missing between "z2.dcm" and "z6.dcm" (4.000 apart along the slice normal, the other slices 2.000): give the whole series',
    });
    expect(fail(at([0, 1, 4])).message).toContain("2 slices are missing between");
    const uneven = readDicomSeries(at([0, 2, 4.04, 6]));
    expect(uneven.volume.dims).toEqual([2, 2, 4]);
    expect(uneven.notes).toContain("the slices are unevenly spaced (1.960 to 2.040): the mean 2.000 is used");
  });

  it("refuses two slices at one position and a single-slice series", () => {
    expect(
      fail([
        { name: "a.dcm", bytes: slice({}, 0) },
        { name: "b.dcm", bytes: slice({}, 0) },
      ]),
    ).toEqual({
      code: "unsupported",
      message:
        'DICOM: "a.dcm" and "b.dcm" lie at the same position (0.000 along the slice normal): the series holds more than one volume (echoes, phases or repeats); drop one of them',
    });
    expect(fail([{ name: "a.dcm", bytes: slice() }]).message).toBe(
      'DICOM: the series CT "(no description)" (1 image, 1.2.826.0.1.3680043.10.1137.2) has a single image; a volume needs at least two slices',
    );
  });
});
