// Several files that make one volume (a DICOM series, a header with its data file) packed into one zip, so that
// they travel as one upload: the browser packs what an instructor picked, and the server reads the zip back with
// openVolumeFiles (open-files.ts), which unpacks it and finds the same names. The zip is the same bytes for the same
// files (entry times come from the files, not the clock), so a stopped upload of a selection resumes when the
// same selection is shared again.
import { zipSync, type Zippable } from "fflate";
import { VolumeError } from "../errors.ts";
import type { NamedBytes } from "./named-bytes.ts";
import { isClutter } from "./zip.ts";

export interface PackableFile extends NamedBytes {
  /** Last modified, in ms since 1970 (File.lastModified); stored as the entry's time. */
  lastModified?: number;
}

export interface PackOptions {
  /** Deflate level, 0 (stored) to 9; default 1 (fast, and DICOM pixels still shrink by about half). */
  level?: 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9;
}

/** Zip times start in 1980 (DOS dates); an older or missing time is stored as 1980-01-01. */
const ZIP_EPOCH = Date.UTC(1980, 0, 1, 12);

/** The path inside the zip: forward slashes, no leading slash, no "." or ".." parts. */
export function packedPath(name: string): string {
  const parts: string[] = [];
  for (const part of name.replace(/\\/g, "/").split("/")) {
    if (part === "" || part === ".") continue;
    if (part === "..") parts.pop();
    else parts.push(part);
  }
  return parts.join("/");
}

/** One zip of `files` under their names (folder paths kept), system clutter (.DS_Store, __MACOSX) left out. */
export function packVolumeFiles(files: readonly PackableFile[], options: PackOptions = {}): Uint8Array {
  const entries: Zippable = {};
  for (const f of files) {
    const path = packedPath(f.name);
    if (path === "" || isClutter(path)) continue;
    if (path in entries)
      throw new VolumeError("bad_option", "zip", `two of the files are named "${path}": pick each file once`);
    const mtime = Math.max(ZIP_EPOCH, f.lastModified ?? 0);
    entries[path] = [f.bytes, { mtime, level: options.level ?? 1 }];
  }
  if (Object.keys(entries).length === 0)
    throw new VolumeError("bad_option", "zip", "there are no files to pack (only folders or system files)");
  return zipSync(entries);
}

/**
 * The name the packed zip goes by: the picked folder's ("series/IM0001.dcm" -> "series.zip"), else the first
 * file's without its extension ("head.nhdr", "head.raw" -> "head.zip").
 */
export function packedName(names: readonly string[]): string {
  const paths = names.map(packedPath).filter((p) => p !== "");
  const folders = new Set(paths.map((p) => (p.includes("/") ? p.split("/")[0] : "")));
  const [folder] = folders;
  if (folders.size === 1 && folder) return `${folder}.zip`;
  const first = [...paths].sort()[0]?.split("/").pop() ?? "";
  const stem = first.replace(/\.(nii\.gz|raw\.gz|[a-z0-9]+)$/i, "");
  return `${stem || "volume"}.zip`;
}
