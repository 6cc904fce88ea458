// What `import` reads: one volume file on disk (a detached header's data file read from beside it), or a zip of
// the files that make one volume (a DICOM series, a header with its data file, any one volume file), opened with
// openVolumeFiles as the browser opens what a user drops. Volumes shared to a course arrive this way when the
// instructor picked several files or a folder (the browser packs them: packages/volume files/pack.ts).
import { open, readFile } from "node:fs/promises";
import { basename } from "node:path";
import {
  detectFormat,
  isZip,
  openVolumeFiles,
  VolumeError,
  type ImportOptions,
  type Volume,
} from "@volumevisual/volume";
import { importVolumeFile } from "@volumevisual/volume/node";

export interface ImportSource {
  volume: Volume;
  /** The format as the summary shows it: "nrrd", or "zip: dicom" for a zipped series. */
  format: string;
  /** What the reader noted (files ignored, series left out, spacing assumed). */
  notes: string[];
}

export async function readImportSource(file: string, options: ImportOptions = {}): Promise<ImportSource> {
  const head = await readHead(file);
  if (!isZip(head) && !/\.zip$/i.test(file)) {
    const volume = await importVolumeFile(file, options);
    return { volume, format: detectFormat(head, file), notes: [] };
  }
  const name = basename(file);
  const bytes = new Uint8Array(await readFile(file));
  const opened = await openVolumeFiles([{ name, bytes }], options);
  if (opened.kind === "needs_raw_parameters")
    throw new VolumeError(
      "bad_option",
      "volume",
      `"${opened.file}" in "${name}" has no header: zip it together with its header (.nhdr or .mhd)`,
    );
  return { volume: opened.volume, format: `zip: ${opened.format}`, notes: opened.notes };
}

async function readHead(file: string): Promise<Uint8Array> {
  // A missing path is left to importVolumeFile, which says "cannot read ... (no such file)"; the head only names the format.
  let handle;
  try {
    handle = await open(file, "r");
    const head = new Uint8Array(4096);
    const { bytesRead } = await handle.read(head, 0, head.length, 0);
    return head.subarray(0, bytesRead);
  } catch {
    return new Uint8Array(0);
  } finally {
    await handle?.close();
  }
}
