// A small DICOM Part 10 writer (PS3.10 section 7: 128-byte preamble, "DICM", group 0002 in explicit VR little
// endian; PS3.5 section 7.1.2 for the data set), written from the standard and independent of the importer, for
// tests, the e2e fixture series and the named broken files. Enough for grey-scale image series; not a general
// writer.

export interface DicomSliceSpec {
  rows: number;
  columns: number;
  /** Stored pixel values, row by row (x fastest). */
  pixels: Uint8Array | Int8Array | Uint16Array | Int16Array;
  seriesUid?: string;
  seriesDescription?: string;
  modality?: string;
  instanceNumber?: number;
  position?: readonly number[];
  orientation?: readonly number[];
  /** [row spacing, column spacing], as the standard orders PixelSpacing. */
  pixelSpacing?: readonly number[];
  sliceThickness?: number;
  slope?: number;
  intercept?: number;
  photometric?: string;
  samplesPerPixel?: number;
  bitsStored?: number;
  /** Default Explicit VR Little Endian; "1.2.840.10008.1.2.2" writes big endian; others are only labelled. */
  transferSyntax?: string;
  /** Leave out the pixel data element. */
  noPixelData?: boolean;
  /** SOP Class UID (default CT Image Storage); "1.2.840.10008.1.3.10" labels a DICOMDIR. */
  sopClassUid?: string;
}

type Value = string | number[] | Uint8Array;
interface Element {
  tag: number;
  vr: string;
  value: Value;
}

const LONG_VRS = new Set(["OB", "OW", "OF", "SQ", "UT", "UN", "UC", "UR"]);

function encodeValue(vr: string, value: Value, le: boolean): Uint8Array {
  if (value instanceof Uint8Array) return value.length % 2 ? concatBytes(value, new Uint8Array(1)) : value;
  if (typeof value === "string") {
    const padded = value.length % 2 ? value + (vr === "UI" ? "\0" : " ") : value;
    return new Uint8Array([...padded].map((c) => c.charCodeAt(0)));
  }
  const size = vr === "UL" ? 4 : 2;
  const out = new Uint8Array(value.length * size);
  const view = new DataView(out.buffer);
  value.forEach((v, i) => (size === 4 ? view.setUint32(i * size, v, le) : view.setUint16(i * size, v, le)));
  return out;
}

function concatBytes(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

function encodeElements(elements: Element[], le: boolean): Uint8Array {
  const parts: Uint8Array[] = [];
  for (const e of [...elements].sort((a, b) => a.tag - b.tag)) {
    const value = encodeValue(e.vr, e.value, le);
    const long = LONG_VRS.has(e.vr);
    const head = new Uint8Array(long ? 12 : 8);
    const view = new DataView(head.buffer);
    view.setUint16(0, e.tag >>> 16, le);
    view.setUint16(2, e.tag & 0xffff, le);
    head[4] = e.vr.charCodeAt(0);
    head[5] = e.vr.charCodeAt(1);
    if (long)
      view.setUint32(8, e.value instanceof Uint8Array && "undefinedLength" in e.value ? 0xffffffff : value.length, le);
    else view.setUint16(6, value.length, le);
    parts.push(head, value);
  }
  return concatBytes(...parts);
}

const RLE_LOSSLESS = "1.2.840.10008.1.2.5";

/** PackBits (PS3.5 G.3.1): repeat runs of 3 or more, literal runs otherwise, 128 bytes at most per run. */
function packBits(bytes: Uint8Array): Uint8Array {
  const out: number[] = [];
  let i = 0;
  while (i < bytes.length) {
    let run = 1;
    while (i + run < bytes.length && run < 128 && bytes[i + run] === bytes[i]) run++;
    if (run >= 3) {
      out.push((1 - run) & 0xff, bytes[i] as number);
      i += run;
      continue;
    }
    const start = i;
    while (i < bytes.length && i - start < 128) {
      if (i + 2 < bytes.length && bytes[i] === bytes[i + 1] && bytes[i] === bytes[i + 2]) break;
      i++;
    }
    out.push(i - start - 1, ...bytes.subarray(start, i));
  }
  if (out.length % 2) out.push(0x80); // -128 is a no-op: pads the segment to even length
  return new Uint8Array(out);
}

/** One RLE frame: the 64-byte header, then one segment per sample byte, most significant first. */
function rleFrame(pixels: DicomSliceSpec["pixels"]): Uint8Array {
  const size = pixels.BYTES_PER_ELEMENT;
  const raw = new Uint8Array(pixels.buffer, pixels.byteOffset, pixels.byteLength);
  const segments: Uint8Array[] = [];
  for (let s = 0; s < size; s++) {
    const plane = new Uint8Array(pixels.length);
    for (let i = 0; i < pixels.length; i++) plane[i] = raw[i * size + (size - 1 - s)] as number;
    segments.push(packBits(plane));
  }
  const header = new Uint8Array(64);
  const view = new DataView(header.buffer);
  view.setUint32(0, size, true);
  let at = 64;
  segments.forEach((seg, s) => {
    view.setUint32(4 + 4 * s, at, true);
    at += seg.length;
  });
  return concatBytes(header, ...segments);
}

/** Encapsulated pixel data (PS3.5 A.4): an empty basic offset table item, one item per fragment, a delimiter. */
function encapsulate(fragments: Uint8Array[]): Uint8Array & { undefinedLength: true } {
  const item = (data: Uint8Array) => {
    const head = new Uint8Array(8);
    const v = new DataView(head.buffer);
    v.setUint16(0, 0xfffe, true);
    v.setUint16(2, 0xe000, true);
    v.setUint32(4, data.length, true);
    return concatBytes(head, data);
  };
  const end = new Uint8Array([0xfe, 0xff, 0xdd, 0xe0, 0, 0, 0, 0]);
  const out = concatBytes(item(new Uint8Array(0)), ...fragments.map(item), end) as Uint8Array & {
    undefinedLength: true;
  };
  out.undefinedLength = true;
  return out;
}

const ds = (values: readonly number[]) => values.map((v) => String(v)).join("\\");

/** One slice as a Part 10 file. */
export function writeDicomSlice(spec: DicomSliceSpec): Uint8Array {
  const syntax = spec.transferSyntax ?? "1.2.840.10008.1.2.1";
  const le = syntax !== "1.2.840.10008.1.2.2";
  const bits = spec.pixels.BYTES_PER_ELEMENT * 8;
  const signed = spec.pixels instanceof Int8Array || spec.pixels instanceof Int16Array;
  const sop = `1.2.826.0.1.3680043.10.1137.${spec.instanceNumber ?? 0}.${spec.rows}`;
  const sopClass = spec.sopClassUid ?? "1.2.840.10008.5.1.4.1.1.2";
  const els: Element[] = [
    { tag: 0x00080016, vr: "UI", value: sopClass },
    { tag: 0x00080018, vr: "UI", value: sop },
    { tag: 0x00080060, vr: "CS", value: spec.modality ?? "CT" },
    { tag: 0x0020000d, vr: "UI", value: "1.2.826.0.1.3680043.10.1137.1" },
    { tag: 0x0020000e, vr: "UI", value: spec.seriesUid ?? "1.2.826.0.1.3680043.10.1137.2" },
    { tag: 0x00280002, vr: "US", value: [spec.samplesPerPixel ?? 1] },
    { tag: 0x00280004, vr: "CS", value: spec.photometric ?? "MONOCHROME2" },
    { tag: 0x00280010, vr: "US", value: [spec.rows] },
    { tag: 0x00280011, vr: "US", value: [spec.columns] },
    { tag: 0x00280100, vr: "US", value: [bits] },
    { tag: 0x00280101, vr: "US", value: [spec.bitsStored ?? bits] },
    { tag: 0x00280102, vr: "US", value: [(spec.bitsStored ?? bits) - 1] },
    { tag: 0x00280103, vr: "US", value: [signed ? 1 : 0] },
  ];
  if (spec.seriesDescription !== undefined) els.push({ tag: 0x0008103e, vr: "LO", value: spec.seriesDescription });
  if (spec.instanceNumber !== undefined) els.push({ tag: 0x00200013, vr: "IS", value: String(spec.instanceNumber) });
  if (spec.position) els.push({ tag: 0x00200032, vr: "DS", value: ds(spec.position) });
  if (spec.orientation) els.push({ tag: 0x00200037, vr: "DS", value: ds(spec.orientation) });
  if (spec.pixelSpacing) els.push({ tag: 0x00280030, vr: "DS", value: ds(spec.pixelSpacing) });
  if (spec.sliceThickness !== undefined) els.push({ tag: 0x00180050, vr: "DS", value: String(spec.sliceThickness) });
  if (spec.intercept !== undefined) els.push({ tag: 0x00281052, vr: "DS", value: String(spec.intercept) });
  if (spec.slope !== undefined) els.push({ tag: 0x00281053, vr: "DS", value: String(spec.slope) });
  if (!spec.noPixelData && syntax === RLE_LOSSLESS) {
    els.push({ tag: 0x7fe00010, vr: "OB", value: encapsulate([rleFrame(spec.pixels)]) });
  } else if (!spec.noPixelData) {
    const raw = new Uint8Array(spec.pixels.buffer, spec.pixels.byteOffset, spec.pixels.byteLength).slice();
    if (!le && bits === 16)
      for (let i = 0; i < raw.length; i += 2) [raw[i], raw[i + 1]] = [raw[i + 1] as number, raw[i] as number];
    els.push({ tag: 0x7fe00010, vr: bits === 8 ? "OB" : "OW", value: raw });
  }
  const body = encodeElements(els, le);
  const metaRest = encodeElements(
    [
      { tag: 0x00020001, vr: "OB", value: new Uint8Array([0, 1]) },
      { tag: 0x00020002, vr: "UI", value: sopClass },
      { tag: 0x00020003, vr: "UI", value: sop },
      { tag: 0x00020010, vr: "UI", value: syntax },
      { tag: 0x00020012, vr: "UI", value: "1.2.826.0.1.3680043.10.1137" },
    ],
    true,
  );
  const groupLength = encodeElements([{ tag: 0x00020000, vr: "UL", value: [metaRest.length] }], true);
  const preamble = new Uint8Array(132);
  preamble.set([0x44, 0x49, 0x43, 0x4d], 128);
  return concatBytes(preamble, groupLength, metaRest, body);
}

export interface DicomSeriesSpec {
  /** Stored values, x fastest then y then slice. */
  dims: readonly [number, number, number];
  pixels: Uint8Array | Int8Array | Uint16Array | Int16Array;
  pixelSpacing?: readonly [number, number];
  /** Distance between slices along the normal. */
  sliceSpacing?: number;
  origin?: readonly [number, number, number];
  orientation?: readonly number[];
  slope?: number;
  intercept?: number;
  seriesUid?: string;
  seriesDescription?: string;
  namePrefix?: string;
}

/** A series of slice files named `<prefix>0001.dcm`..., positions stepping along the orientation's normal. */
export function writeDicomSeries(spec: DicomSeriesSpec): { name: string; bytes: Uint8Array }[] {
  const [nx, ny, nz] = spec.dims;
  const o = spec.orientation ?? [1, 0, 0, 0, 1, 0];
  const n = [
    (o[1] as number) * (o[5] as number) - (o[2] as number) * (o[4] as number),
    (o[2] as number) * (o[3] as number) - (o[0] as number) * (o[5] as number),
    (o[0] as number) * (o[4] as number) - (o[1] as number) * (o[3] as number),
  ];
  const origin = spec.origin ?? [0, 0, 0];
  const step = spec.sliceSpacing ?? 1;
  const Ctor = spec.pixels.constructor as new (b: ArrayBufferLike, o: number, l: number) => DicomSliceSpec["pixels"];
  const files: { name: string; bytes: Uint8Array }[] = [];
  for (let z = 0; z < nz; z++) {
    const pixels = new Ctor(
      spec.pixels.buffer,
      spec.pixels.byteOffset + z * nx * ny * spec.pixels.BYTES_PER_ELEMENT,
      nx * ny,
    );
    const position = origin.map((v, i) => Number((v + z * step * (n[i] as number)).toFixed(6)));
    files.push({
      name: `${spec.namePrefix ?? "IM"}${String(z + 1).padStart(4, "0")}.dcm`,
      bytes: writeDicomSlice({
        rows: ny,
        columns: nx,
        pixels,
        instanceNumber: z + 1,
        position,
        orientation: o,
        pixelSpacing: spec.pixelSpacing ?? [1, 1],
        ...(spec.slope !== undefined ? { slope: spec.slope } : {}),
        ...(spec.intercept !== undefined ? { intercept: spec.intercept } : {}),
        ...(spec.seriesUid !== undefined ? { seriesUid: spec.seriesUid } : {}),
        ...(spec.seriesDescription !== undefined ? { seriesDescription: spec.seriesDescription } : {}),
      }),
    });
  }
  return files;
}
