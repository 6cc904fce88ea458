// One DICOM Part 10 file, parsed with dicom-parser (cornerstone's maintained parser, which runs in browsers and
// workers): the attributes that place its image(s) in a volume, and where its native pixel data lies. Pixel values
// are decoded later (see decode-pixels.ts) so a series is checked whole before anything large is allocated.
import dicomParser, { type DataSet } from "dicom-parser";
import { inflateSync } from "fflate";
import { VolumeError } from "../errors.ts";
import { decodeRleFrames } from "./rle.ts";
import { COMPRESSED_SYNTAXES, NATIVE_SYNTAXES, transferSyntaxName } from "./transfer-syntaxes.ts";

export const F = "DICOM";

const DICOMDIR_CLASS = "1.2.840.10008.1.3.10";
const IMPLICIT_LE = "1.2.840.10008.1.2";
const RLE_LOSSLESS = "1.2.840.10008.1.2.5";

/** One image plane: a single-frame file, or one frame of a multi-frame file. */
export interface DicomFrame {
  position: [number, number, number] | null;
  orientation: [number, number, number, number, number, number] | null;
  slope: number;
  intercept: number;
  /** Byte offset of this frame's pixels in `file.bytes`. */
  offset: number;
}

export interface DicomFile {
  name: string;
  /** The bytes the frame offsets point into: the (inflated) file, or its decoded RLE frames. */
  bytes: Uint8Array;
  transferSyntax: string;
  littleEndian: boolean;
  seriesUid: string;
  seriesNumber: number | null;
  seriesDescription: string;
  modality: string;
  rows: number;
  columns: number;
  bitsAllocated: number;
  bitsStored: number;
  signed: boolean;
  photometric: string;
  pixelSpacing: [number, number] | null;
  sliceThickness: number | null;
  spacingBetweenSlices: number | null;
  instanceNumber: number | null;
  frames: DicomFrame[];
}

/** Whether the bytes look like DICOM: "DICM" after the 128-byte preamble. */
export function isDicom(bytes: Uint8Array): boolean {
  return (
    bytes.length >= 132 && bytes[128] === 0x44 && bytes[129] === 0x49 && bytes[130] === 0x43 && bytes[131] === 0x4d
  );
}

/** A file without pixel data that belongs in no volume (a DICOMDIR, a report): say so instead of failing. */
export interface DicomNonImage {
  name: string;
  seriesUid: string;
  reason: string;
}

function numbers(ds: DataSet, tag: string): number[] | null {
  const text = ds.string(tag);
  if (text === undefined || text.trim() === "") return null;
  const values = text.split("\\").map((s) => Number(s.trim()));
  return values.every(Number.isFinite) ? values : null;
}

function number(ds: DataSet, tag: string): number | null {
  const v = numbers(ds, tag);
  return v && v.length > 0 ? (v[0] as number) : null;
}

function triple(v: number[] | null): [number, number, number] | null {
  return v && v.length >= 3 ? [v[0] as number, v[1] as number, v[2] as number] : null;
}

function six(v: number[] | null): DicomFrame["orientation"] {
  return v && v.length >= 6 ? (v.slice(0, 6) as [number, number, number, number, number, number]) : null;
}

function us(ds: DataSet, tag: string): number | null {
  const el = ds.elements[tag];
  if (!el || el.length < 2) return null;
  return ds.uint16(tag) ?? null;
}

/** The first item's data set of a sequence inside `ds`, if any. */
function item(ds: DataSet | undefined, tag: string, index = 0): DataSet | undefined {
  return ds?.elements[tag]?.items?.[index]?.dataSet;
}

function describe(err: unknown): string {
  if (typeof err === "string") return err;
  if (err instanceof Error) return err.message;
  if (err && typeof err === "object" && "exception" in err) return String(err.exception);
  return String(err);
}

function parse(name: string, bytes: Uint8Array): DataSet {
  const inflater = (arr: Uint8Array, position: number): Uint8Array => {
    let inflated: Uint8Array;
    try {
      inflated = inflateSync(arr.subarray(position));
    } catch (err) {
      throw new VolumeError(
        "bad_compression",
        F,
        `"${name}": the deflated data set does not inflate (${describe(err)})`,
      );
    }
    const full = new Uint8Array(position + inflated.length);
    full.set(arr.subarray(0, position));
    full.set(inflated, position);
    return full;
  };
  try {
    if (isDicom(bytes)) return dicomParser.parseDicom(bytes, { inflater });
    // Some writers leave out the preamble and meta header: a bare implicit-VR data set starting at group 0008.
    return dicomParser.parseDicom(bytes, { TransferSyntaxUID: IMPLICIT_LE });
  } catch (err) {
    if (err instanceof VolumeError) throw err;
    const detail = describe(err);
    const cut = /past end|overrun|end of buffer|beyond|buffer|offset is outside/i.test(detail);
    throw new VolumeError(
      cut ? "truncated" : "bad_header",
      F,
      `"${name}" is ${cut ? "cut short" : "not a readable DICOM file"} (${detail.replace(/^dicomParser[.:]\w+: /, "")})`,
    );
  }
}

/** Parses one file; returns a non-image answer for files that hold no image, throws for broken ones. */
export function readDicomFile(name: string, bytes: Uint8Array): DicomFile | DicomNonImage {
  const ds = parse(name, bytes);
  const sopClass = ds.string("x00020002") ?? ds.string("x00080016") ?? "";
  const seriesUid = ds.string("x0020000e") ?? "";
  if (sopClass === DICOMDIR_CLASS || ds.elements.x00041220)
    return { name, seriesUid, reason: "a DICOMDIR (an index of the other files)" };
  const syntax = ds.string("x00020010") ?? IMPLICIT_LE;
  const pixel = ds.elements.x7fe00010;
  if (!pixel) {
    if (ds.elements.x00280010)
      throw new VolumeError("bad_header", F, `"${name}" has image attributes but no pixel data`);
    return { name, seriesUid, reason: `not an image (${ds.string("x00080060") ?? "no modality"}, no pixel data)` };
  }
  const compressed = COMPRESSED_SYNTAXES[syntax];
  const rle = syntax === RLE_LOSSLESS;
  if (rle && !pixel.encapsulatedPixelData)
    throw new VolumeError("bad_header", F, `"${name}" is labelled RLE Lossless but its pixel data is not encapsulated`);
  if (!rle && (compressed || pixel.encapsulatedPixelData)) {
    throw new VolumeError(
      "unsupported",
      F,
      `"${name}" stores its pixels compressed as ${transferSyntaxName(syntax)}, which this importer does not decode: ` +
        `convert the series to uncompressed DICOM (for example with "gdcmconv --raw" or "dcmdjpeg") and drop it again`,
    );
  }
  const native = rle ? { littleEndian: true } : NATIVE_SYNTAXES[syntax];
  if (!native) throw new VolumeError("unsupported", F, `"${name}" uses the unknown transfer syntax ${syntax}`);

  const rows = us(ds, "x00280010");
  const columns = us(ds, "x00280011");
  const bitsAllocated = us(ds, "x00280100");
  if (!rows || !columns) throw new VolumeError("bad_header", F, `"${name}" has no valid Rows and Columns`);
  if (bitsAllocated !== 8 && bitsAllocated !== 16 && bitsAllocated !== 32)
    throw new VolumeError(
      "unsupported",
      F,
      `"${name}" has BitsAllocated ${bitsAllocated ?? "missing"}; 8, 16 or 32 are read`,
    );
  const bitsStored = us(ds, "x00280101") ?? bitsAllocated;
  if (bitsStored < 1 || bitsStored > bitsAllocated)
    throw new VolumeError("bad_header", F, `"${name}" has BitsStored ${bitsStored} for BitsAllocated ${bitsAllocated}`);
  const samples = us(ds, "x00280002") ?? 1;
  const photometric = (ds.string("x00280004") ?? "MONOCHROME2").trim().toUpperCase();
  if (samples !== 1 || !photometric.startsWith("MONOCHROME"))
    throw new VolumeError(
      "unsupported",
      F,
      `"${name}" has PhotometricInterpretation ${photometric} with ${samples} sample(s) per pixel; only grey-scale (MONOCHROME) images make a volume`,
    );
  const frameCount = number(ds, "x00280008") ?? 1;
  if (!Number.isInteger(frameCount) || frameCount < 1)
    throw new VolumeError("bad_header", F, `"${name}" has NumberOfFrames ${frameCount}`);
  const frameBytes = rows * columns * (bitsAllocated / 8);
  let pixelBytes = ds.byteArray as Uint8Array;
  let pixelStart = pixel.dataOffset;
  if (rle) {
    // One fragment per frame (PS3.5 A.4.2); decoded up front into native little-endian samples.
    const all = pixelBytes;
    const fragments = (pixel.fragments ?? []).map((fr) => all.subarray(fr.position, fr.position + fr.length));
    if (fragments.length !== frameCount)
      throw new VolumeError(
        "bad_header",
        F,
        `"${name}" has ${fragments.length} RLE fragments for ${frameCount} frame(s); one per frame is read`,
      );
    pixelBytes = decodeRleFrames(name, fragments, rows * columns, bitsAllocated / 8);
    pixelStart = 0;
  }
  // Checked here, before anything is allocated: a header may promise far more than the file holds.
  const have = rle ? pixelBytes.length : Math.min(pixel.length, Math.max(0, bytes.length - pixel.dataOffset));
  if (frameBytes * frameCount > have)
    throw new VolumeError(
      "truncated",
      F,
      `"${name}": ${frameCount} frame(s) of ${columns}x${rows} at ${bitsAllocated} bits need ${frameBytes * frameCount} bytes of pixel data, the file holds ${have}`,
    );

  const shared = item(ds, "x52009229");
  const perFrame = ds.elements.x52009230?.items;
  const measures = item(shared, "x00289110") ?? item(perFrame?.[0]?.dataSet, "x00289110");
  const pixelSpacing =
    numbers(ds, "x00280030") ?? (measures && numbers(measures, "x00280030")) ?? numbers(ds, "x00181164");
  const topOrientation = six(numbers(ds, "x00200037"));
  const sharedOrientation = six(numbers(item(shared, "x00209116") ?? ds, "x00200037"));
  const slope = number(ds, "x00281053") ?? 1;
  const intercept = number(ds, "x00281052") ?? 0;
  const sharedRescale = item(shared, "x00289145");
  const frames: DicomFrame[] = [];
  for (let f = 0; f < frameCount; f++) {
    const fg = perFrame?.[f]?.dataSet;
    const rescale = item(fg, "x00289145") ?? sharedRescale;
    frames.push({
      position: triple(numbers(item(fg, "x00209113") ?? ds, "x00200032")),
      orientation: six(numbers(item(fg, "x00209116") ?? ds, "x00200037")) ?? sharedOrientation ?? topOrientation,
      slope: (rescale && number(rescale, "x00281053")) ?? slope,
      intercept: (rescale && number(rescale, "x00281052")) ?? intercept,
      offset: pixelStart + f * frameBytes,
    });
  }
  // Only multi-frame files carry per-frame positions; a single-frame file's position is its own.
  if (frameCount > 1 && !perFrame) for (const frame of frames) frame.position = null;
  return {
    name,
    bytes: pixelBytes,
    transferSyntax: syntax,
    littleEndian: native.littleEndian,
    seriesUid,
    seriesNumber: number(ds, "x00200011"),
    seriesDescription: (ds.string("x0008103e") ?? "").trim(),
    modality: (ds.string("x00080060") ?? "").trim(),
    rows,
    columns,
    bitsAllocated,
    bitsStored,
    signed: us(ds, "x00280103") === 1,
    photometric,
    pixelSpacing:
      pixelSpacing && pixelSpacing.length >= 2 ? [pixelSpacing[0] as number, pixelSpacing[1] as number] : null,
    sliceThickness: number(ds, "x00180050") ?? (measures ? number(measures, "x00180050") : null),
    spacingBetweenSlices: number(ds, "x00180088") ?? (measures ? number(measures, "x00180088") : null),
    instanceNumber: number(ds, "x00200013"),
    frames,
  };
}
