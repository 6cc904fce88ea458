// Packs the files an instructor picked to share (a DICOM series, a header with its data file) into one zip, off
// the page's thread: deflating a few hundred MB would freeze the panel for seconds. See pack-files.ts.
import { packVolumeFiles } from "@volumevisual/volume";
import type { PackReply, PackRequest } from "./pack-files.ts";

const post = (reply: PackReply, transfer: Transferable[] = []) =>
  (self as unknown as { postMessage(m: PackReply, t: Transferable[]): void }).postMessage(reply, transfer);

self.onmessage = async (e: MessageEvent<PackRequest>) => {
  try {
    const files = await Promise.all(
      e.data.files.map(async (f, i) => ({
        name: e.data.names[i] ?? f.name,
        bytes: new Uint8Array(await f.arrayBuffer()),
        lastModified: f.lastModified,
      })),
    );
    const zip = packVolumeFiles(files);
    post({ ok: true, zip }, [zip.buffer]);
  } catch (err) {
    post({ ok: false, message: err instanceof Error ? err.message : String(err) });
  }
};
