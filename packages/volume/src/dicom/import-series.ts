// A DICOM series (a folder's files, several dropped files, a zip's entries) into one Volume. Files are grouped by
// SeriesInstanceUID; the largest series is read and the others are named in `notes`. Everything about the series
// (sizes, orientations, the pixel data each file must hold) is checked before the volume is allocated.
import { VolumeError } from "../errors.ts";
import type { NamedBytes } from "../files/named-bytes.ts";
import { checkVoxelBudget, DEFAULT_MAX_BYTES, swapBytes } from "../io/bytes.ts";
import { createVolume, voxelArray, type Vec3, type Volume, type VoxelArray, type VoxelType } from "../volume.ts";
import { F, readDicomFile, type DicomFile, type DicomNonImage } from "./dicom-file.ts";
import { orderPlanes, type Plane } from "./slice-order.ts";

export interface DicomSeriesOptions {
  /** Refuse volumes whose voxels take more bytes than this (default 2 GiB). */
  maxBytes?: number;
  /** Read this SeriesInstanceUID instead of the largest series. */
  seriesUid?: string;
}

export interface DicomSeriesSummary {
  uid: string;
  description: string;
  modality: string;
  images: number;
}

export interface DicomSeriesResult {
  volume: Volume;
  series: DicomSeriesSummary;
  /** Other series in the drop that were not read. */
  ignoredSeries: DicomSeriesSummary[];
  /** Files that are DICOM but hold no image (a DICOMDIR, a report), with why. */
  ignoredFiles: { name: string; reason: string }[];
  /** What the user should know: ordering fallbacks, uneven spacing, ignored series. */
  notes: string[];
}

function summary(files: DicomFile[]): DicomSeriesSummary {
  const f = files[0] as DicomFile;
  const description = f.seriesDescription || (f.seriesNumber !== null ? `series ${f.seriesNumber}` : "");
  return {
    uid: f.seriesUid,
    description,
    modality: f.modality,
    images: files.reduce((n, x) => n + x.frames.length, 0),
  };
}

const describeSeries = (s: DicomSeriesSummary) =>
  `${s.modality || "?"} "${s.description || "(no description)"}" (${s.images} image${s.images === 1 ? "" : "s"}, ${s.uid || "no UID"})`;

const HOST_LE = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
type Stored = Uint8Array | Int8Array | Uint16Array | Int16Array | Uint32Array | Int32Array | Float64Array;

/**
 * The stored values of one plane: a view of the file's bytes where alignment and byte order allow, else a copy;
 * masked to BitsStored and sign-extended (PS3.5 8.1.1) when fewer bits are stored than allocated.
 */
function planeValues(file: DicomFile, offset: number, count: number): Stored {
  const size = file.bitsAllocated / 8;
  const Typed =
    size === 1
      ? file.signed
        ? Int8Array
        : Uint8Array
      : size === 2
        ? file.signed
          ? Int16Array
          : Uint16Array
        : file.signed
          ? Int32Array
          : Uint32Array;
  const start = file.bytes.byteOffset + offset;
  let values: Stored;
  if (start % size === 0 && (size === 1 || file.littleEndian === HOST_LE)) {
    values = new Typed(file.bytes.buffer as ArrayBuffer, start, count);
  } else {
    const copy = file.bytes.slice(offset, offset + count * size);
    if (size > 1 && file.littleEndian !== HOST_LE) swapBytes(copy, size);
    values = new Typed(copy.buffer, 0, count);
  }
  if (file.bitsStored === file.bitsAllocated) return values;
  const bits = file.bitsStored;
  const mask = 2 ** bits - 1;
  const sign = 2 ** (bits - 1);
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    // Reinterpret as unsigned, keep the stored bits, then sign-extend from the high bit.
    const raw = (values[i] as number) < 0 ? (values[i] as number) + 2 ** file.bitsAllocated : (values[i] as number);
    const m = raw % (mask + 1);
    out[i] = file.signed && m >= sign ? m - 2 * sign : m;
  }
  return out;
}

// Small hot loops of their own, so the engine optimizes each for the one array type it meets.
function minMax(values: Stored): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < values.length; i++) {
    const v = values[i] as number;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return [min, max];
}

function rescaleInto(out: VoxelArray, base: number, values: Stored, slope: number, intercept: number): void {
  if (slope === 1 && intercept === 0) {
    out.set(values, base);
    return;
  }
  for (let i = 0; i < values.length; i++) out[base + i] = (values[i] as number) * slope + intercept;
}

/** The narrowest voxel type that holds every rescaled value exactly. */
function outputType(lo: number, hi: number, integral: boolean, bitsAllocated: number): VoxelType {
  if (!integral) return "float32";
  if (bitsAllocated === 8 && lo >= 0 && hi <= 255) return "uint8";
  if (bitsAllocated === 8 && lo >= -128 && hi <= 127) return "int8";
  if (lo >= -32768 && hi <= 32767) return "int16";
  if (lo >= 0 && hi <= 65535) return "uint16";
  if (lo >= -2147483648 && hi <= 2147483647) return "int32";
  return "float32";
}

function checkConsistent(files: DicomFile[]): void {
  const first = files[0] as DicomFile;
  for (const f of files) {
    if (f.rows !== first.rows || f.columns !== first.columns)
      throw new VolumeError(
        "bad_header",
        F,
        `"${f.name}" is ${f.columns}x${f.rows}, "${first.name}" of the same series ${first.columns}x${first.rows}: ` +
          "all images of a series need the same size",
      );
    if (f.bitsAllocated !== first.bitsAllocated || f.signed !== first.signed)
      throw new VolumeError(
        "bad_header",
        F,
        `"${f.name}" stores ${f.bitsAllocated}-bit ${f.signed ? "signed" : "unsigned"} pixels, "${first.name}" ` +
          `${first.bitsAllocated}-bit ${first.signed ? "signed" : "unsigned"}: the images do not form one volume`,
      );
  }
}

/** Reads the files of a DICOM series into a volume, with notes on what was assumed or left out. */
export function readDicomSeries(input: readonly NamedBytes[], options: DicomSeriesOptions = {}): DicomSeriesResult {
  if (input.length === 0) throw new VolumeError("bad_option", F, "no files were given");
  const images: DicomFile[] = [];
  const nonImages: DicomNonImage[] = [];
  for (const { name, bytes } of input) {
    const parsed = readDicomFile(name, bytes);
    if ("frames" in parsed) images.push(parsed);
    else nonImages.push(parsed);
  }
  if (images.length === 0) {
    const list = nonImages.map((n) => `"${n.name}" is ${n.reason}`).join("; ");
    throw new VolumeError("bad_header", F, `none of the files holds an image: ${list}`);
  }
  const bySeries = new Map<string, DicomFile[]>();
  for (const f of images) bySeries.set(f.seriesUid, [...(bySeries.get(f.seriesUid) ?? []), f]);
  const groups = [...bySeries.values()].map((files) => ({ files, s: summary(files) }));
  groups.sort((a, b) => {
    const size = (g: typeof a) => g.s.images * (g.files[0] as DicomFile).rows * (g.files[0] as DicomFile).columns;
    return size(b) - size(a) || b.s.images - a.s.images;
  });
  let chosen = groups[0] as (typeof groups)[number];
  if (options.seriesUid !== undefined) {
    const hit = groups.find((g) => g.s.uid === options.seriesUid);
    if (!hit)
      throw new VolumeError(
        "bad_option",
        F,
        `no series ${options.seriesUid} among the files (they hold ${groups.map((g) => describeSeries(g.s)).join(", ")})`,
      );
    chosen = hit;
  }
  const files = chosen.files;
  // A file without pixel data inside the image series is a broken image, not a report to skip.
  const brokenMember = nonImages.find(
    (n) => n.seriesUid !== "" && n.seriesUid === chosen.s.uid && !n.reason.startsWith("a DICOMDIR"),
  );
  if (brokenMember)
    throw new VolumeError("bad_header", F, `"${brokenMember.name}" belongs to the series but holds no pixel data`);
  checkConsistent(files);
  const notes: string[] = [];
  const ignoredSeries = groups.filter((g) => g !== chosen).map((g) => g.s);
  if (ignoredSeries.length > 0)
    notes.push(
      `read ${describeSeries(chosen.s)}; ignored ${ignoredSeries.length} other series: ${ignoredSeries.map(describeSeries).join(", ")}`,
    );
  const first = files[0] as DicomFile;
  if (files.some((f) => f.photometric === "MONOCHROME1"))
    notes.push(
      "the images are MONOCHROME1 (high values shown dark in the scanner's viewer); values are kept as stored",
    );

  const planes: Plane[] = files.flatMap((file) => file.frames.map((frame, index) => ({ file, frame, index })));
  if (planes.length < 2)
    throw new VolumeError(
      "unsupported",
      F,
      `the series ${describeSeries(chosen.s)} has a single image; a volume needs at least two slices`,
    );
  const ordered = orderPlanes(planes);
  notes.push(...ordered.notes);

  const nx = first.columns;
  const ny = first.rows;
  const nz = ordered.planes.length;
  const plane = nx * ny;

  // First pass: the rescaled range, which decides the voxel type. Nothing large is allocated yet.
  let lo = Infinity;
  let hi = -Infinity;
  let integral = true;
  for (const p of ordered.planes) {
    const [min, max] = minMax(planeValues(p.file, p.frame.offset, plane));
    const { slope, intercept } = p.frame;
    if (!Number.isInteger(slope) || !Number.isInteger(intercept)) integral = false;
    const a = min * slope + intercept;
    const b = max * slope + intercept;
    lo = Math.min(lo, a, b);
    hi = Math.max(hi, a, b);
  }
  const type = outputType(lo, hi, integral, first.bitsAllocated);
  const count = checkVoxelBudget(F, [nx, ny, nz], type, options.maxBytes ?? DEFAULT_MAX_BYTES);
  const data = voxelArray(type, count);
  for (let z = 0; z < nz; z++) {
    const p = ordered.planes[z] as Plane;
    rescaleInto(data, z * plane, planeValues(p.file, p.frame.offset, plane), p.frame.slope, p.frame.intercept);
  }
  // PixelSpacing is "row spacing\column spacing": the distance between rows (y) first, then between columns (x).
  let spacingXY: [number, number] = [1, 1];
  if (first.pixelSpacing && first.pixelSpacing.every((s) => s > 0))
    spacingXY = [first.pixelSpacing[1], first.pixelSpacing[0]];
  else notes.push("no PixelSpacing: 1 is used in-plane");
  const spacing: Vec3 = [spacingXY[0], spacingXY[1], ordered.step];
  // Integer results are exact, so the first pass's range is the volume's; float32 rounding is measured instead.
  const volume = createVolume({
    dims: [nx, ny, nz],
    data,
    type,
    spacing,
    origin: ordered.origin,
    ...(type === "float32" ? {} : { range: [lo, hi] as const }),
  });
  return {
    volume,
    series: chosen.s,
    ignoredSeries,
    ignoredFiles: nonImages.map((n) => ({ name: n.name, reason: n.reason })),
    notes,
  };
}

/** A DICOM series as a Volume; `readDicomSeries` also says which series was read and what was assumed. */
export function importDicomSeries(files: readonly NamedBytes[], options: DicomSeriesOptions = {}): Volume {
  return readDicomSeries(files, options).volume;
}
