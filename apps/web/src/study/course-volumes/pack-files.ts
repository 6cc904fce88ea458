// The files an instructor picked to share, made one upload: a single file goes as it is; several (the files of a
// DICOM series, a folder, a .nhdr or .mhd header with its data file) are packed into one zip by packages/volume's
// packVolumeFiles in a worker (pack-worker.ts), which the server's importer unpacks with openVolumeFiles. The zip
// is the same bytes for the same files and keeps their newest time, so tus-js-client finds a stopped upload of
// the same selection again and resumes it.
import { packedName } from "@volumevisual/volume";
import { pickedName } from "../../lib/dom/picked-files.ts";

export interface PackRequest {
  files: File[];
  /** Each file's name with its folder path ("series/IM0001.dcm") when a folder was picked. */
  names: string[];
}
export type PackReply = { ok: true; zip: Uint8Array } | { ok: false; message: string };

export { pickedName };

/** What a lone pick that needs a second file should be told, or null ("head.nhdr" keeps its voxels elsewhere). */
export function missingPartner(files: readonly File[]): string | null {
  if (files.length !== 1) return null;
  const name = files[0]!.name;
  const ext = /\.(nhdr|mhd|hdr)$/i.exec(name)?.[1]?.toLowerCase();
  if (!ext) return null;
  const data = ext === "hdr" ? ".img" : ".raw";
  return `${name} is a header that keeps its voxels in a separate file: choose it together with its data file (${data}), or choose the folder.`;
}

/** The one file to upload: the picked file, or a zip of the picked files named for their folder or first file. */
export async function uploadFileOf(files: readonly File[]): Promise<File> {
  if (files.length === 1) return files[0]!;
  const names = files.map(pickedName);
  const worker = new Worker(new URL("./pack-worker.ts", import.meta.url), { type: "module", name: "vv-share-pack" });
  try {
    const reply = await new Promise<PackReply>((resolve, reject) => {
      worker.onmessage = (e: MessageEvent<PackReply>) => resolve(e.data);
      worker.onerror = (e) => reject(new Error(e.message || "the packing worker failed"));
      worker.postMessage({ files: [...files], names } satisfies PackRequest);
    });
    if (!reply.ok) throw new Error(`The files could not be packed for sharing: ${reply.message}.`);
    const lastModified = Math.max(...files.map((f) => f.lastModified));
    return new File([reply.zip as Uint8Array<ArrayBuffer>], packedName(names), {
      type: "application/zip",
      lastModified,
    });
  } finally {
    worker.terminate();
  }
}
