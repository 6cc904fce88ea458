// openVolumeFiles: whatever a user dropped (one file, a header with its data file, a folder of DICOM, a zip)
// becomes one Volume, or a request for the raw layout with ranked guesses. Each format's reading is left to
// importVolume and readDicomSeries; this only decides which files make the volume and hands a detached header the
// data file it names from among the others.
import { readDicomSeries, type DicomSeriesOptions } from "../dicom/import-series.ts";
import { isDicom } from "../dicom/dicom-file.ts";
import { VolumeError } from "../errors.ts";
import { detectFormat, importVolume } from "../formats/import.ts";
import { isGzip } from "../io/bytes.ts";
import type { ImportOptions, VolumeFormat } from "../formats/options.ts";
import { importRaw, layoutFromFileName } from "../formats/raw.ts";
import { guessRawLayouts, type RawGuess } from "../formats/raw-guesses.ts";
import { BYTES_PER_VOXEL, type Volume } from "../volume.ts";
import type { NamedBytes } from "./named-bytes.ts";
import { isClutter, isZip, unzipFiles } from "./zip.ts";

const F = "volume";

export interface OpenFilesOptions extends ImportOptions, DicomSeriesOptions {
  /** Refuse zips whose entries declare more bytes than this in all (default: maxBytes, else 2 GiB). */
  maxZipBytes?: number;
}

export type OpenedVolumeFiles =
  | {
      kind: "volume";
      volume: Volume;
      format: VolumeFormat | "dicom";
      /** A name to show: the header's, the raw file's, or the DICOM series' description. */
      name: string;
      /** The files the volume was read from. */
      used: string[];
      /** What the user should know: ignored files and series, ordering fallbacks, assumptions. */
      notes: string[];
    }
  | {
      kind: "needs_raw_parameters";
      /** The headerless file; open it again with dims, type, endian, spacing and headerBytes in the options. */
      file: string;
      byteLength: number;
      /** Ranked layouts that fit the byte count and name, best first; may be empty. */
      guesses: RawGuess[];
      notes: string[];
    };

const baseName = (path: string) => path.split(/[\\/]/).pop() ?? path;
const dirName = (path: string) => {
  const parts = path.split(/[\\/]/);
  parts.pop();
  return parts.join("/");
};
/** "a/./b/../c" -> "a/c", for names a header gives relative to its folder. */
function normalize(path: string): string {
  const out: string[] = [];
  for (const part of path.replace(/\\/g, "/").split("/")) {
    if (part === "" || part === ".") continue;
    if (part === "..") out.pop();
    else out.push(part);
  }
  return out.join("/");
}

/** The dropped file a header names: same path relative to the header, else the one file with that base name. */
function findNamed(files: readonly NamedBytes[], header: string, wanted: string): NamedBytes | undefined {
  const path = normalize(`${dirName(header)}/${wanted}`).toLowerCase();
  const exact = files.find((f) => normalize(f.name).toLowerCase() === path);
  if (exact) return exact;
  const base = baseName(wanted).toLowerCase();
  const byBase = files.filter((f) => baseName(f.name).toLowerCase() === base);
  return byBase.length === 1 ? byBase[0] : undefined;
}

type Kind = "dicom" | "header" | "raw" | "unknown";

function classify(file: NamedBytes): { kind: Kind; format?: VolumeFormat } {
  if (isDicom(file.bytes) || /\.dcm$/i.test(file.name)) return { kind: "dicom" };
  try {
    const format = detectFormat(file.bytes, baseName(file.name));
    // detectFormat takes any gzip file for a .nii.gz; a gzipped data file (ct.raw.gz, brain.img.gz) is data.
    if (format === "nifti" && isGzip(file.bytes) && !/\.(nii|hdr)\.gz$/i.test(file.name))
      return { kind: "raw", format: "raw" };
    return format === "raw" ? { kind: "raw", format } : { kind: "header", format };
  } catch {
    // A name with no extension is most often a headerless dump; anything else we cannot place.
    return /\.[a-z0-9]{1,5}$/i.test(baseName(file.name)) ? { kind: "unknown" } : { kind: "raw", format: "raw" };
  }
}

const list = (names: string[]) => names.map((n) => `"${n}"`).join(", ");

/** Unpacks zips in place, dropping clutter; returns the files and notes on what was unpacked. */
function expand(files: readonly NamedBytes[], options: OpenFilesOptions): { files: NamedBytes[]; notes: string[] } {
  const out: NamedBytes[] = [];
  const notes: string[] = [];
  let budget = options.maxZipBytes ?? options.maxBytes;
  for (const f of files) {
    if (isClutter(f.name)) continue;
    if (isZip(f.bytes) || /\.zip$/i.test(f.name)) {
      const inner = unzipFiles(f.name, f.bytes, budget !== undefined ? { maxBytes: budget } : {});
      if (budget !== undefined) budget -= inner.reduce((n, x) => n + x.bytes.length, 0);
      const nested = inner.filter((x) => isZip(x.bytes));
      if (nested.length > 0)
        notes.push(`zips inside "${f.name}" were not unpacked: ${list(nested.map((x) => x.name))}`);
      out.push(...inner.filter((x) => !isZip(x.bytes)));
      notes.push(`unpacked ${inner.length} file${inner.length === 1 ? "" : "s"} from "${f.name}"`);
    } else out.push(f);
  }
  return { files: out, notes };
}

/**
 * Decides what the dropped files are and reads them: a single volume file, a detached header (.nhdr, .mhd, .hdr)
 * with the data file it names, a DICOM series (several series: the largest, the others noted), zips of any of
 * these, or one headerless raw file. A raw file is read when `options` give `dims` and `type` or its name gives
 * a layout that fits its size; otherwise the answer asks for the layout, with guesses. Rejects with a VolumeError.
 */
export async function openVolumeFiles(
  input: readonly NamedBytes[],
  options: OpenFilesOptions = {},
): Promise<OpenedVolumeFiles> {
  if (input.length === 0) throw new VolumeError("bad_option", F, "no files were given");
  const { files, notes } = expand(input, options);
  if (files.length === 0)
    throw new VolumeError("bad_option", F, `nothing to open in ${list(input.map((f) => f.name))}: no volume files`);
  const empty = files.filter((f) => f.bytes.length === 0);
  if (empty.length === files.length)
    throw new VolumeError(
      "truncated",
      F,
      `${list(empty.map((f) => f.name))} ${empty.length === 1 ? "is" : "are"} empty (0 bytes)`,
    );

  const sorted = {
    dicom: [] as NamedBytes[],
    header: [] as NamedBytes[],
    raw: [] as NamedBytes[],
    unknown: [] as NamedBytes[],
  };
  for (const f of files) if (f.bytes.length > 0) sorted[classify(f).kind].push(f);
  const { dicom, header, raw, unknown } = sorted;
  const ignoredNote = (used: Set<string>) => {
    const rest = files.filter((f) => !used.has(f.name)).map((f) => f.name);
    if (rest.length > 0) notes.push(`ignored ${rest.length} other file${rest.length === 1 ? "" : "s"}: ${list(rest)}`);
  };

  if (header.length > 1) {
    throw new VolumeError(
      "bad_option",
      F,
      `several volumes were dropped together (${list(header.map((f) => f.name))}): open one at a time`,
    );
  }
  if (header.length === 1) {
    const main = header[0] as NamedBytes;
    const used = new Set([main.name]);
    const detachedData = (wanted: string): Promise<Uint8Array> => {
      const hit = findNamed(files, main.name, wanted);
      if (!hit)
        return Promise.reject(
          new Error(
            `it is not among the dropped files (${list(files.map((f) => f.name))}); drop it together with "${baseName(main.name)}"`,
          ),
        );
      used.add(hit.name);
      return Promise.resolve(hit.bytes);
    };
    const volume = await importVolume(main.bytes, baseName(main.name), { ...options, detachedData });
    ignoredNote(used);
    const format = detectFormat(main.bytes, baseName(main.name));
    return { kind: "volume", volume, format, name: baseName(main.name), used: [...used], notes };
  }
  if (dicom.length > 0) {
    const result = readDicomSeries(dicom, options);
    notes.push(...result.notes);
    if (result.ignoredFiles.length > 0)
      notes.push(`skipped ${result.ignoredFiles.map((f) => `"${f.name}" (${f.reason})`).join(", ")}`);
    const used = new Set(dicom.map((f) => f.name));
    ignoredNote(used);
    const name =
      result.series.description || (dicom.length === 1 ? baseName((dicom[0] as NamedBytes).name) : "DICOM series");
    return { kind: "volume", volume: result.volume, format: "dicom", name, used: [...used], notes };
  }
  if (raw.length > 1) {
    throw new VolumeError(
      "bad_option",
      F,
      `${list(raw.map((f) => f.name))} have no header: open one headerless file at a time, or drop its header (.nhdr, .mhd) with it`,
    );
  }
  if (raw.length === 1) {
    const file = raw[0] as NamedBytes;
    ignoredNote(new Set([file.name]));
    const fromName = layoutFromFileName(file.name);
    const name = baseName(file.name);
    if (options.dims && options.type) {
      const volume = importRaw(file.bytes, name, options);
      return { kind: "volume", volume, format: "raw", name, used: [file.name], notes };
    }
    if (fromName.dims && fromName.type) {
      const need = fromName.dims[0] * fromName.dims[1] * fromName.dims[2] * BYTES_PER_VOXEL[fromName.type];
      if (need === file.bytes.length - (options.headerBytes ?? 0)) {
        const volume = importRaw(file.bytes, name, options);
        return { kind: "volume", volume, format: "raw", name, used: [file.name], notes };
      }
      notes.push(
        `the name says ${fromName.dims.join("x")} of ${fromName.type} (${need} bytes), the file holds ${file.bytes.length}`,
      );
    }
    const guesses = guessRawLayouts(file.bytes.length, name, file.bytes.subarray(0, 1 << 18));
    return { kind: "needs_raw_parameters", file: file.name, byteLength: file.bytes.length, guesses, notes };
  }
  const first = unknown[0] as NamedBytes;
  try {
    detectFormat(first.bytes, baseName(first.name));
  } catch (err) {
    if (unknown.length === 1) throw err;
  }
  throw new VolumeError(
    "unknown_format",
    F,
    `none of ${list(unknown.map((f) => f.name))} is a volume: use .nrrd/.nhdr, .nii/.nii.gz, .vti, .mhd/.mha, .vtk, .raw, DICOM files or a zip of them`,
  );
}
