// Zip archives of volume files (a zipped DICOM folder, a header with its data file), unpacked with fflate, which
// runs in browsers and workers. The central directory is read first and the archive refused before anything is
// inflated when its entries declare more than the byte budget (a zip bomb), or more than deflate can produce
// (fflate's own check, 1032:1).
import { unzipSync, type UnzipFileInfo } from "fflate";
import { VolumeError } from "../errors.ts";
import { DEFAULT_MAX_BYTES } from "../io/bytes.ts";
import type { NamedBytes } from "./named-bytes.ts";

const F = "zip";

export interface UnzipLimits {
  /** Refuse archives whose entries declare more bytes than this, in all (default 2 GiB). */
  maxBytes?: number;
  /** Refuse archives with more entries than this (default 20000). */
  maxEntries?: number;
}

export const isZip = (bytes: Uint8Array) =>
  bytes.length >= 4 && bytes[0] === 0x50 && bytes[1] === 0x4b && (bytes[2] === 3 || bytes[2] === 5);

/** System clutter that archivers and file managers add: never a volume, never worth a note. */
export function isClutter(path: string): boolean {
  const parts = path.split(/[\\/]/);
  const base = parts[parts.length - 1] ?? "";
  return base === "" || base.startsWith(".") || parts.includes("__MACOSX") || /^(thumbs\.db|desktop\.ini)$/i.test(base);
}

function describe(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}

/** The archive's files (folders and clutter left out), with their paths inside it as names. */
export function unzipFiles(zipName: string, bytes: Uint8Array, limits: UnzipLimits = {}): NamedBytes[] {
  const maxBytes = limits.maxBytes ?? DEFAULT_MAX_BYTES;
  const maxEntries = limits.maxEntries ?? 20000;
  const entries: UnzipFileInfo[] = [];
  try {
    unzipSync(bytes, {
      filter: (info) => {
        entries.push(info);
        return false;
      },
    });
  } catch (err) {
    // fflate refuses here, before inflating, an entry that claims more than deflate can produce from its bytes.
    throw new VolumeError(
      "bad_header",
      F,
      `"${zipName}" is not a readable zip archive, or an entry claims more bytes than it can hold (${describe(err)})`,
    );
  }
  const wanted = entries.filter((e) => !e.name.endsWith("/") && !isClutter(e.name));
  if (wanted.length > maxEntries)
    throw new VolumeError(
      "too_large",
      F,
      `"${zipName}" holds ${wanted.length} files, more than the ${maxEntries} read`,
    );
  let total = 0;
  for (const e of wanted) {
    if (e.compression !== 0 && e.compression !== 8)
      throw new VolumeError(
        "unsupported",
        F,
        `"${e.name}" in "${zipName}" uses compression method ${e.compression}; only stored and deflated entries are read`,
      );
    total += e.originalSize;
  }
  if (total > maxBytes)
    throw new VolumeError(
      "too_large",
      F,
      `"${zipName}" unpacks to ${total} bytes, more than the limit of ${maxBytes}: nothing was unpacked`,
    );
  const names = new Set(wanted.map((e) => e.name));
  let unpacked: Record<string, Uint8Array>;
  try {
    unpacked = unzipSync(bytes, { filter: (info) => names.has(info.name) });
  } catch (err) {
    throw new VolumeError(
      "bad_compression",
      F,
      `"${zipName}" has an entry that does not unpack (${describe(err)}; encrypted archives are not read)`,
    );
  }
  return wanted.map((e) => ({ name: e.name, bytes: unpacked[e.name] as Uint8Array }));
}
