// Accepting a finished upload: the file is given its own name (the importers detect the format from the name and
// the first bytes; the several files of a DICOM series or a detached header arrive as one zip the browser packed,
// which the importer unpacks), checked and put into catalogue form by the catalogue's own importer in a child
// process (`npm run datasets -- import FILE --id ID`: the same code that adds a shipped volume, with suggested
// defaults, and off the API's event loop), then copied into the storage, the entry last. A file the importer
// refuses is answered with the importer's message and nothing of it is kept.
import { spawn } from "node:child_process";
import { createReadStream } from "node:fs";
import { mkdir, readdir, readFile, rename, rm } from "node:fs/promises";
import { join, relative, sep } from "node:path";
import { cliPath } from "@volumevisual/datasets";
import { DatasetEntrySchema, type DatasetEntry } from "@volumevisual/quiz-schema";
import { catalogueKey, type CourseVolumeService } from "./service.ts";

export class VolumeRefusedError extends Error {
  override name = "VolumeRefusedError";
}

export interface AcceptRequest {
  id: string;
  /** The finished upload's bytes on disk (moved away from there). */
  uploadPath: string;
  fileName: string;
  title: string;
  description: string;
}

/** A file name safe on any disk that keeps the extension the importers read ("CT head (1).nii.gz" -> "CT_head__1_.nii.gz"). */
export function localFileName(name: string): string {
  const base = name.split(/[\\/]/).pop() ?? "";
  const safe = base.replace(/[^A-Za-z0-9._-]/g, "_").replace(/^[.]+/, "");
  return safe.slice(-120) || "volume";
}

function runImport(file: string, root: string, id: string): Promise<{ code: number | null; stderr: string }> {
  return new Promise((done) => {
    const child = spawn(process.execPath, ["--import", "tsx", cliPath, "import", file, "--id", id, "--root", root], {
      stdio: ["ignore", "ignore", "pipe"],
      env: process.env,
    });
    let stderr = "";
    child.stderr.on("data", (chunk: Buffer) => (stderr = (stderr + chunk.toString()).slice(-4000)));
    child.once("error", (err) => done({ code: 1, stderr: err.message }));
    child.once("exit", (code) => done({ code, stderr }));
  });
}

/**
 * The importer's own sentence ("NRRD: sizes 64 64 64 of uint8 need 262144 bytes, the file holds 1000"), with the
 * server's staging folder taken out of any path it names (a lone .nhdr: "cannot read head.raw (no such file)").
 */
export function importerMessage(stderr: string, folder: string): string {
  const line = stderr.trim().split("\n").filter(Boolean).pop() ?? "";
  const text = line.replace(/^datasets: /, "").trim() || "the file could not be read as a volume";
  return text.split(`${folder}${sep}`).join("").split(folder).join("");
}

async function filesUnder(dir: string): Promise<string[]> {
  const out: string[] = [];
  for (const e of await readdir(dir, { withFileTypes: true, recursive: true })) {
    if (e.isFile()) out.push(join(e.parentPath, e.name));
  }
  return out;
}

export async function acceptUpload(service: CourseVolumeService, req: AcceptRequest): Promise<DatasetEntry> {
  const stage = join(service.stagingDir, req.id);
  await rm(stage, { recursive: true, force: true });
  await mkdir(join(stage, "upload"), { recursive: true });
  try {
    const file = join(stage, "upload", localFileName(req.fileName));
    await rename(req.uploadPath, file);
    const root = join(stage, "root");
    const { code, stderr } = await runImport(file, root, req.id);
    if (code !== 0) throw new VolumeRefusedError(importerMessage(stderr, join(stage, "upload")));
    const imported = JSON.parse(await readFile(join(root, "catalogue", `${req.id}.json`), "utf8")) as object;
    const entry = DatasetEntrySchema.parse({
      ...imported,
      title: req.title,
      description: req.description || `Shared to this course from ${req.fileName}.`,
      spacingUnit: "unit",
      credit: {
        acknowledgement: "Shared to this course by one of its instructors.",
        license: "As the instructor who shared it states; for this course only.",
        source: req.fileName.slice(0, 500),
      },
      paper: null,
      notes: [],
    });
    for (const path of await filesUnder(join(root, "volumes"))) {
      await service.storage.put(
        `volumes/${relative(join(root, "volumes"), path).split(sep).join("/")}`,
        createReadStream(path),
      );
    }
    // The entry last: a volume is listed only once its file is whole.
    await service.storage.put(catalogueKey(req.id), Buffer.from(`${JSON.stringify(entry, null, 1)}\n`));
    return entry;
  } finally {
    await rm(stage, { recursive: true, force: true });
  }
}
