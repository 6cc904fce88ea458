// VTK XML ImageData (.vti; docs.vtk.org "VTK XML File Formats"): an XML document whose point-data DataArray holds
// the voxels as ascii text, inline base64 ("binary") or in the AppendedData section (raw bytes or base64), each
// optionally zlib-compressed in blocks (vtkZLibDataCompressor), behind a UInt32 or UInt64 header.
import { VolumeError } from "../errors.ts";
import { decodeBase64 } from "../io/base64.ts";
import {
  checkVoxelBudget,
  DEFAULT_MAX_BYTES,
  indexOfAscii,
  latin1,
  parseAsciiVoxels,
  parseNumbers,
  readVoxels,
} from "../io/bytes.ts";
import { checkInflatable, inflate } from "../io/compression.ts";
import { findElements, type XmlElement } from "../io/xml-tags.ts";
import { BYTES_PER_VOXEL, createVolume, type Vec3, type Volume, type VoxelType } from "../volume.ts";
import type { ImportOptions } from "./options.ts";

const F = "VTI";

const TYPES: Record<string, VoxelType> = {
  Int8: "int8",
  UInt8: "uint8",
  Int16: "int16",
  UInt16: "uint16",
  Int32: "int32",
  UInt32: "uint32",
  Float32: "float32",
  Float64: "float64",
  Char: "int8",
  UnsignedChar: "uint8",
  Short: "int16",
  UnsignedShort: "uint16",
  Int: "int32",
  UnsignedInt: "uint32",
  Float: "float32",
  Double: "float64",
};

type HeaderType = "UInt32" | "UInt64";

interface Context {
  littleEndian: boolean;
  headerType: HeaderType;
  wordSize: number;
  compressed: boolean;
  maxBytes: number;
}

function word(bytes: Uint8Array, at: number, ctx: Context): number {
  if (at + ctx.wordSize > bytes.length) throw new VolumeError("truncated", F, "the data ends inside its binary header");
  const view = new DataView(bytes.buffer, bytes.byteOffset + at, ctx.wordSize);
  if (ctx.headerType === "UInt32") return view.getUint32(0, ctx.littleEndian);
  const value = view.getBigUint64(0, ctx.littleEndian);
  if (value > BigInt(Number.MAX_SAFE_INTEGER))
    throw new VolumeError("bad_header", F, `a binary header value ${value} is too large`);
  return Number(value);
}

/** Reads the length-prefixed (or block-compressed) payload at `at`; returns the uncompressed bytes. */
async function payload(bytes: Uint8Array, at: number, need: number, what: string, ctx: Context): Promise<Uint8Array> {
  if (!ctx.compressed) {
    const n = word(bytes, at, ctx);
    if (n !== need) {
      throw new VolumeError(
        need > n ? "truncated" : "bad_header",
        F,
        `${what} need ${need} bytes, the array header says ${n}`,
      );
    }
    const start = at + ctx.wordSize;
    if (bytes.length - start < need)
      throw new VolumeError(
        "truncated",
        F,
        `${what} need ${need} bytes, the file holds ${Math.max(0, bytes.length - start)}`,
      );
    return bytes.subarray(start, start + need);
  }
  const blocks = word(bytes, at, ctx);
  const blockSize = word(bytes, at + ctx.wordSize, ctx);
  const lastSize = word(bytes, at + 2 * ctx.wordSize, ctx);
  const total = blocks === 0 ? 0 : (blocks - 1) * blockSize + (lastSize || blockSize);
  if (total !== need) {
    throw new VolumeError(
      total < need ? "truncated" : "bad_header",
      F,
      `${what} need ${need} bytes, the compressed header promises ${total}`,
    );
  }
  if (blocks > need + 1 || at + (3 + blocks) * ctx.wordSize > bytes.length)
    throw new VolumeError(
      "bad_header",
      F,
      `the compressed header claims ${blocks} blocks, more than the data can hold`,
    );
  // The block sizes must fit in the file and be able to inflate to `need` before `need` bytes are allocated.
  let compressedTotal = 0;
  for (let b = 0; b < blocks; b++) compressedTotal += word(bytes, at + (3 + b) * ctx.wordSize, ctx);
  const dataStart = at + (3 + blocks) * ctx.wordSize;
  if (dataStart + compressedTotal > bytes.length)
    throw new VolumeError(
      "truncated",
      F,
      `${what}: the ${blocks} compressed blocks take ${compressedTotal} bytes, the file holds ${bytes.length - dataStart}`,
    );
  checkInflatable(F, `${what}: the compressed data`, compressedTotal, need);
  const out = new Uint8Array(need);
  let src = dataStart;
  let dst = 0;
  for (let b = 0; b < blocks; b++) {
    const csize = word(bytes, at + (3 + b) * ctx.wordSize, ctx);
    if (src + csize > bytes.length)
      throw new VolumeError("truncated", F, `compressed block ${b + 1} of ${blocks} ends past the end of the file`);
    const usize = b === blocks - 1 ? lastSize || blockSize : blockSize;
    const block = await inflate(bytes.subarray(src, src + csize), "deflate", {
      format: F,
      what: `compressed block ${b + 1} of ${blocks}`,
      expectedBytes: usize,
      maxBytes: ctx.maxBytes,
    });
    out.set(block, dst);
    dst += usize;
    src += csize;
  }
  return out;
}

function pickArray(pointData: XmlElement, xml: string, name: string | undefined): XmlElement {
  const arrays = findElements(xml, "DataArray", pointData.contentStart, pointData.contentEnd);
  if (arrays.length === 0) throw new VolumeError("bad_header", F, "PointData holds no DataArray");
  const wanted = name ?? pointData.attributes.get("Scalars");
  if (wanted !== undefined) {
    const hit = arrays.find((a) => a.attributes.get("Name") === wanted);
    if (hit) return hit;
    if (name !== undefined) {
      const names = arrays.map((a) => a.attributes.get("Name") ?? "(unnamed)").join(", ");
      throw new VolumeError("bad_header", F, `no point-data array "${name}" (the file has ${names})`);
    }
  }
  return arrays.find((a) => (a.attributes.get("NumberOfComponents") ?? "1") === "1") ?? (arrays[0] as XmlElement);
}

export async function importVti(bytes: Uint8Array, options: ImportOptions = {}): Promise<Volume> {
  const maxBytes = options.maxBytes ?? DEFAULT_MAX_BYTES;
  const appendedAt = indexOfAscii(bytes, "<AppendedData");
  let appendedStart = -1;
  let xmlEnd = bytes.length;
  if (appendedAt >= 0) {
    const close = bytes.indexOf(62 /* > */, appendedAt);
    const underscore = close < 0 ? -1 : bytes.indexOf(95 /* _ */, close);
    if (underscore < 0) throw new VolumeError("bad_header", F, 'AppendedData has no "_" marker before its data');
    appendedStart = underscore + 1;
    xmlEnd = appendedStart;
  }
  const xml = latin1(bytes, 0, xmlEnd);
  const root = findElements(xml, "VTKFile")[0];
  if (!root) throw new VolumeError("bad_header", F, "no <VTKFile> element");
  const fileType = root.attributes.get("type");
  if (fileType !== "ImageData")
    throw new VolumeError(
      "unsupported",
      F,
      `VTKFile type "${fileType ?? "?"}" is not ImageData (only .vti volumes are read)`,
    );
  const headerType = (root.attributes.get("header_type") ?? "UInt32") as HeaderType;
  if (headerType !== "UInt32" && headerType !== "UInt64")
    throw new VolumeError("bad_header", F, `header_type "${String(headerType)}" is not UInt32 or UInt64`);
  const compressor = root.attributes.get("compressor");
  if (compressor && compressor !== "vtkZLibDataCompressor")
    throw new VolumeError("unsupported", F, `compressor ${compressor} is not supported (only vtkZLibDataCompressor)`);
  const byteOrder = root.attributes.get("byte_order") ?? "LittleEndian";
  const ctx: Context = {
    littleEndian: byteOrder !== "BigEndian",
    headerType,
    wordSize: headerType === "UInt64" ? 8 : 4,
    compressed: compressor === "vtkZLibDataCompressor",
    maxBytes,
  };

  const image = findElements(xml, "ImageData")[0];
  if (!image) throw new VolumeError("bad_header", F, "no <ImageData> element");
  const extentText = image.attributes.get("WholeExtent");
  if (!extentText) throw new VolumeError("bad_header", F, "ImageData has no WholeExtent");
  const e = parseNumbers(F, "WholeExtent", extentText, 6);
  const dims = [0, 1, 2].map((i) => (e[2 * i + 1] as number) - (e[2 * i] as number) + 1) as unknown as Vec3;
  if (dims.some((d) => !Number.isInteger(d) || d < 1))
    throw new VolumeError("bad_header", F, `WholeExtent "${extentText}" does not describe a grid`);
  const spacing = parseNumbers(F, "Spacing", image.attributes.get("Spacing") ?? "1 1 1", 3).map(
    (s) => Math.abs(s) || 1,
  ) as unknown as Vec3;
  const o = parseNumbers(F, "Origin", image.attributes.get("Origin") ?? "0 0 0", 3);
  const origin = o.map((v, i) => v + (e[2 * i] as number) * (spacing[i] as number)) as unknown as Vec3;

  const pieces = findElements(xml, "Piece", image.contentStart, image.contentEnd);
  if (pieces.length !== 1)
    throw new VolumeError("unsupported", F, `the image has ${pieces.length} pieces; only single-piece files are read`);
  const piece = pieces[0] as XmlElement;
  const pointData = findElements(xml, "PointData", piece.contentStart, piece.contentEnd)[0];
  if (!pointData || pointData.selfClosing)
    throw new VolumeError("unsupported", F, "the file has no point data (cell data is not read)");
  const array = pickArray(pointData, xml, options.arrayName);
  const typeName = array.attributes.get("type") ?? "";
  const type = TYPES[typeName];
  if (!type) {
    if (/Int64|Long/.test(typeName)) throw new VolumeError("unsupported", F, `array type ${typeName} is not supported`);
    throw new VolumeError("bad_header", F, `unknown array type "${typeName}"`);
  }
  const components = Number(array.attributes.get("NumberOfComponents") ?? "1");
  if (components !== 1)
    throw new VolumeError(
      "unsupported",
      F,
      `array "${array.attributes.get("Name") ?? ""}" has ${components} components; only scalars are read`,
    );

  const count = checkVoxelBudget(F, dims, type, maxBytes);
  const need = count * BYTES_PER_VOXEL[type];
  const what = `WholeExtent ${extentText.trim()} of ${typeName}`;
  const format = array.attributes.get("format") ?? "ascii";
  let raw: Uint8Array;
  if (format === "ascii") {
    const data = parseAsciiVoxels(F, xml.slice(array.contentStart, array.contentEnd), type, count, what);
    return createVolume({ dims, data, type, spacing: options.spacing ?? spacing, origin: options.origin ?? origin });
  } else if (format === "binary") {
    const decoded = decodeBase64(xml, array.contentStart, array.contentEnd);
    if (!decoded) throw new VolumeError("bad_header", F, "the inline binary data is not base64");
    raw = await payload(decoded, 0, need, what, ctx);
  } else if (format === "appended") {
    if (appendedStart < 0)
      throw new VolumeError("bad_header", F, 'the array is "appended" but the file has no AppendedData');
    const offset = Number(array.attributes.get("offset") ?? "NaN");
    if (!Number.isInteger(offset) || offset < 0)
      throw new VolumeError("bad_header", F, "the appended array has no valid offset");
    const appended = findElements(xml, "AppendedData")[0];
    const encoding = appended?.attributes.get("encoding") ?? "raw";
    if (encoding === "base64") {
      const end = indexOfAscii(bytes, "</AppendedData>", appendedStart);
      const text = latin1(bytes, appendedStart + offset, end < 0 ? bytes.length : end);
      const decoded = decodeBase64(text);
      if (!decoded) throw new VolumeError("bad_header", F, "the appended base64 data holds characters outside base64");
      raw = await payload(decoded, 0, need, what, ctx);
    } else if (encoding === "raw") {
      raw = await payload(bytes, appendedStart + offset, need, what, ctx);
    } else {
      throw new VolumeError("unsupported", F, `AppendedData encoding "${encoding}" is not raw or base64`);
    }
  } else {
    throw new VolumeError("bad_header", F, `DataArray format "${format}" is not ascii, binary or appended`);
  }
  const data = readVoxels(F, raw, 0, type, count, ctx.littleEndian, what);
  return createVolume({ dims, data, type, spacing: options.spacing ?? spacing, origin: options.origin ?? origin });
}
