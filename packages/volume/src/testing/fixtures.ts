// Small files in every format, written in tests straight from each format's specification (independently of the
// importers), so the importers are checked against bytes laid out the way the spec says.
import { encodeBase64 } from "../io/base64.ts";
import { HOST_LITTLE_ENDIAN, swapBytes } from "../io/bytes.ts";
import { deflate } from "../io/compression.ts";
import { BYTES_PER_VOXEL, createVolume, voxelArray, type Vec3, type Volume, type VoxelType } from "../volume.ts";

/** A deterministic volume whose values span the type (negative for signed types, fractional for floats). */
export function sampleVolume(type: VoxelType, dims: Vec3 = [5, 4, 3], spacing: Vec3 = [0.5, 1, 2]): Volume {
  const n = dims[0] * dims[1] * dims[2];
  const data = voxelArray(type, n);
  const big = {
    uint8: 255,
    int8: 127,
    uint16: 65535,
    int16: 32767,
    uint32: 4e9,
    int32: 2e9,
    float32: 1e6,
    float64: 1e12,
  }[type];
  const signed = !type.startsWith("uint");
  for (let i = 0; i < n; i++) {
    const t = (i * 37) % n;
    let v = (t / Math.max(1, n - 1)) * big;
    if (signed && i % 2 === 1) v = -v;
    data[i] = type.startsWith("float") ? v + 0.25 : Math.round(v);
  }
  return createVolume({ dims, data, type, spacing, origin: [1, -2, 3] });
}

export function voxelBytes(volume: Volume, littleEndian = true): Uint8Array {
  const bytes = new Uint8Array(
    volume.data.buffer.slice(volume.data.byteOffset, volume.data.byteOffset + volume.data.byteLength),
  );
  if (littleEndian !== HOST_LITTLE_ENDIAN) swapBytes(bytes, BYTES_PER_VOXEL[volume.type]);
  return bytes;
}

const ascii = (s: string) => new Uint8Array([...s].map((c) => c.charCodeAt(0)));
export function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
const asciiValues = (v: Volume) => Array.from(v.data as ArrayLike<number>, (x) => String(x)).join(" ");

// ── NRRD (teem.sourceforge.net/nrrd/format.html) ──
const NRRD_TYPE: Record<VoxelType, string> = {
  uint8: "uchar",
  int8: "signed char",
  uint16: "unsigned short",
  int16: "short",
  uint32: "uint",
  int32: "int",
  float32: "float",
  float64: "double",
};
export async function nrrdFile(
  v: Volume,
  opts: { encoding: "raw" | "gzip" | "ascii"; endian?: "little" | "big"; detached?: string; directions?: boolean },
): Promise<{ header: Uint8Array; data: Uint8Array }> {
  const le = (opts.endian ?? "little") === "little";
  const lines = [
    "NRRD0004",
    "# written by a VolumeVisual test",
    `type: ${NRRD_TYPE[v.type]}`,
    "dimension: 3",
    `sizes: ${v.dims.join(" ")}`,
    opts.directions
      ? `space directions: (${v.spacing[0]},0,0) (0,${v.spacing[1]},0) (0,0,${v.spacing[2]})`
      : `spacings: ${v.spacing.join(" ")}`,
    ...(opts.directions ? ["space: right-anterior-superior", `space origin: (${v.origin.join(",")})`] : []),
    `encoding: ${opts.encoding}`,
    `endian: ${le ? "little" : "big"}`,
    "key:=value",
    ...(opts.detached ? [`data file: ${opts.detached}`] : []),
  ];
  let data: Uint8Array;
  if (opts.encoding === "ascii") data = ascii(asciiValues(v) + "\n");
  else if (opts.encoding === "gzip") data = await deflate(voxelBytes(v, le), "gzip");
  else data = voxelBytes(v, le);
  const header = ascii(lines.join("\n") + "\n" + (opts.detached ? "" : "\n"));
  return { header: opts.detached ? header : concat(header, data), data };
}

// ── NIfTI-1 (nifti1.h) ──
const NIFTI_CODE: Record<VoxelType, number> = {
  uint8: 2,
  int16: 4,
  int32: 8,
  float32: 16,
  float64: 64,
  int8: 256,
  uint16: 512,
  uint32: 768,
};
export async function niftiFile(
  v: Volume,
  opts: { gzip?: boolean; littleEndian?: boolean; slope?: number; intercept?: number; pair?: boolean } = {},
): Promise<{ file: Uint8Array; img?: Uint8Array }> {
  const le = opts.littleEndian ?? true;
  const header = new Uint8Array(352);
  const view = new DataView(header.buffer);
  view.setInt32(0, 348, le);
  view.setInt16(40, 3, le);
  v.dims.forEach((d, i) => view.setInt16(42 + 2 * i, d, le));
  view.setInt16(70, NIFTI_CODE[v.type], le);
  view.setInt16(72, BYTES_PER_VOXEL[v.type] * 8, le);
  view.setFloat32(76, 1, le);
  v.spacing.forEach((s, i) => view.setFloat32(80 + 4 * i, s, le));
  view.setFloat32(108, opts.pair ? 0 : 352, le);
  view.setFloat32(112, opts.slope ?? 0, le);
  view.setFloat32(116, opts.intercept ?? 0, le);
  view.setInt16(252, 1, le); // qform_code: scanner
  v.origin.forEach((o, i) => view.setFloat32(268 + 4 * i, o, le));
  header.set(ascii(opts.pair ? "ni1\0" : "n+1\0"), 344);
  const data = voxelBytes(v, le);
  if (opts.pair) return { file: header.subarray(0, 348), img: data };
  const file = concat(header, data);
  return { file: opts.gzip ? await deflate(file, "gzip") : file };
}

// ── VTK XML ImageData (docs.vtk.org, "VTK XML File Formats") ──
const VTK_TYPE: Record<VoxelType, string> = {
  uint8: "UInt8",
  int8: "Int8",
  uint16: "UInt16",
  int16: "Int16",
  uint32: "UInt32",
  int32: "Int32",
  float32: "Float32",
  float64: "Float64",
};
function headerWords(values: number[], headerType: "UInt32" | "UInt64", le: boolean): Uint8Array {
  const size = headerType === "UInt64" ? 8 : 4;
  const out = new Uint8Array(values.length * size);
  const view = new DataView(out.buffer);
  values.forEach((x, i) => (size === 8 ? view.setBigUint64(i * 8, BigInt(x), le) : view.setUint32(i * 4, x, le)));
  return out;
}
export async function vtiFile(
  v: Volume,
  opts: {
    format: "ascii" | "binary" | "appended";
    compressed?: boolean;
    headerType?: "UInt32" | "UInt64";
    appendedEncoding?: "raw" | "base64";
    blockSize?: number;
    bigEndian?: boolean;
  },
): Promise<Uint8Array> {
  const headerType = opts.headerType ?? "UInt32";
  const le = !opts.bigEndian;
  const raw = voxelBytes(v, le);
  let header: Uint8Array;
  let body: Uint8Array;
  if (opts.compressed) {
    const blockSize = opts.blockSize ?? 64;
    const blocks: Uint8Array[] = [];
    for (let at = 0; at < raw.length; at += blockSize)
      blocks.push(await deflate(raw.subarray(at, at + blockSize), "deflate"));
    const last = raw.length % blockSize;
    header = headerWords([blocks.length, blockSize, last, ...blocks.map((b) => b.length)], headerType, le);
    body = concat(...blocks);
  } else {
    header = headerWords([raw.length], headerType, le);
    body = raw;
  }
  const extent = `0 ${v.dims[0] - 1} 0 ${v.dims[1] - 1} 0 ${v.dims[2] - 1}`;
  const attrs = `type="${VTK_TYPE[v.type]}" Name="density" NumberOfComponents="1"`;
  let arrayXml: string;
  let appended: Uint8Array | null = null;
  if (opts.format === "ascii") arrayXml = `<DataArray ${attrs} format="ascii">\n${asciiValues(v)}\n</DataArray>`;
  else if (opts.format === "binary")
    // VTK encodes the header and the data as two separate base64 runs.
    arrayXml = `<DataArray ${attrs} format="binary">\n${encodeBase64(header)}${encodeBase64(body)}\n</DataArray>`;
  else {
    arrayXml = `<DataArray ${attrs} format="appended" offset="0"/>`;
    appended =
      opts.appendedEncoding === "base64" ? ascii(encodeBase64(header) + encodeBase64(body)) : concat(header, body);
  }
  const xml =
    `<?xml version="1.0"?>\n<VTKFile type="ImageData" version="1.0" byte_order="${le ? "LittleEndian" : "BigEndian"}" ` +
    `header_type="${headerType}"${opts.compressed ? ' compressor="vtkZLibDataCompressor"' : ""}>\n` +
    `  <ImageData WholeExtent="${extent}" Origin="${v.origin.join(" ")}" Spacing="${v.spacing.join(" ")}">\n` +
    `    <Piece Extent="${extent}">\n      <PointData Scalars="density">\n        <DataArray type="Float32" Name="other" NumberOfComponents="3" format="ascii">0 0 0</DataArray>\n        ${arrayXml}\n      </PointData>\n      <CellData/>\n    </Piece>\n  </ImageData>\n`;
  if (!appended) return ascii(xml + "</VTKFile>\n");
  return concat(
    ascii(xml + `  <AppendedData encoding="${opts.appendedEncoding ?? "raw"}">\n   _`),
    appended,
    ascii("\n  </AppendedData>\n</VTKFile>\n"),
  );
}

// ── MetaImage (ITK MetaIO) ──
const MET_TYPE: Record<VoxelType, string> = {
  uint8: "MET_UCHAR",
  int8: "MET_CHAR",
  uint16: "MET_USHORT",
  int16: "MET_SHORT",
  uint32: "MET_UINT",
  int32: "MET_INT",
  float32: "MET_FLOAT",
  float64: "MET_DOUBLE",
};
export async function metaImageFile(
  v: Volume,
  opts: { local: boolean; compressed?: boolean; msb?: boolean; dataFile?: string },
): Promise<{ header: Uint8Array; data: Uint8Array }> {
  const raw = voxelBytes(v, !opts.msb);
  const data = opts.compressed ? await deflate(raw, "deflate") : raw;
  const lines = [
    "ObjectType = Image",
    "NDims = 3",
    `BinaryData = True`,
    `BinaryDataByteOrderMSB = ${opts.msb ? "True" : "False"}`,
    `CompressedData = ${opts.compressed ? "True" : "False"}`,
    ...(opts.compressed ? [`CompressedDataSize = ${data.length}`] : []),
    "TransformMatrix = 1 0 0 0 1 0 0 0 1",
    `Offset = ${v.origin.join(" ")}`,
    `ElementSpacing = ${v.spacing.join(" ")}`,
    `DimSize = ${v.dims.join(" ")}`,
    `ElementType = ${MET_TYPE[v.type]}`,
    `ElementDataFile = ${opts.local ? "LOCAL" : (opts.dataFile ?? "volume.raw")}`,
  ];
  const header = ascii(lines.join("\n") + "\n");
  return { header: opts.local ? concat(header, data) : header, data };
}

// ── Legacy VTK (docs.vtk.org, "Simple Legacy Formats"): binary is big-endian ──
const LEGACY_TYPE: Record<VoxelType, string> = {
  uint8: "unsigned_char",
  int8: "char",
  uint16: "unsigned_short",
  int16: "short",
  uint32: "unsigned_int",
  int32: "int",
  float32: "float",
  float64: "double",
};
export function legacyVtkFile(v: Volume, opts: { binary: boolean; version1?: boolean }): Uint8Array {
  const lines = [
    `# vtk DataFile Version ${opts.version1 ? "1.0" : "3.0"}`,
    "a VolumeVisual test volume",
    opts.binary ? "BINARY" : "ASCII",
    "DATASET STRUCTURED_POINTS",
    `DIMENSIONS ${v.dims.join(" ")}`,
    `${opts.version1 ? "ASPECT_RATIO" : "SPACING"} ${v.spacing.join(" ")}`,
    `ORIGIN ${v.origin.join(" ")}`,
    `POINT_DATA ${v.data.length}`,
    `SCALARS density ${LEGACY_TYPE[v.type]}${opts.version1 ? "" : " 1"}`,
    "LOOKUP_TABLE default",
  ];
  const header = ascii(lines.join("\n") + "\n");
  return opts.binary ? concat(header, voxelBytes(v, false)) : concat(header, ascii(asciiValues(v) + "\n"));
}
