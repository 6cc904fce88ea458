// A data set catalogue, for headless rendering by id (CLI --datasets/--dataset, the grader, the image endpoint):
// <root>/catalogue/<id>.json validated by the manifest schema, the volume read from <root>/volumes/. It reads the
// files the data pipeline ships, and imports none of its code (the renderer depends on volume and quiz-schema only).
// The root is always the caller's (the API's DATASETS_ROOT, the CLI's --datasets): the renderer does not know where
// the repository keeps its catalogue. The last few volumes stay in memory, so rendering many parameter sets of one
// data set reads it once.
import { readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { DatasetEntrySchema, datasetVariable, type DatasetEntry } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import { importVolumeFile } from "@volumevisual/volume/node";
import { RenderError } from "./headless-renderer.ts";

const KEEP = 2;
const cache = new Map<string, Promise<Volume>>();

/** The entry of data set `id` in the catalogue at `root` (the folder holding catalogue/ and volumes/). */
export async function loadCatalogueEntry(root: string, id: string): Promise<DatasetEntry> {
  if (!/^[a-z0-9]+(-[a-z0-9]+)*$/.test(id)) throw new RenderError("unknown_dataset", `no data set "${id}"`);
  let json: unknown;
  try {
    json = JSON.parse(await readFile(resolve(root, "catalogue", `${id}.json`), "utf8"));
  } catch {
    throw new RenderError("unknown_dataset", `no data set "${id}" in the catalogue`);
  }
  const parsed = DatasetEntrySchema.safeParse(json);
  if (!parsed.success)
    throw new RenderError("volume", `catalogue/${id}.json is invalid: ${parsed.error.issues[0]?.message}`);
  return parsed.data;
}

/** The volume of a data set's variable (its default variable without one) in the catalogue at `root`. */
export async function loadCatalogueVolume(root: string, id: string, variable?: string): Promise<Volume> {
  const entry = await loadCatalogueEntry(root, id);
  const v = datasetVariable(entry, variable);
  if (!v) {
    throw new RenderError(
      "unknown_dataset",
      `data set "${id}" has no variable "${variable ?? ""}" (it has ${entry.variables.map((x) => x.id).join(", ")})`,
    );
  }
  const path = resolve(root, "volumes", v.file);
  let volume = cache.get(path);
  if (volume) cache.delete(path);
  else {
    volume = importVolumeFile(path);
    volume.catch(() => cache.delete(path));
  }
  cache.set(path, volume);
  while (cache.size > KEEP) cache.delete(cache.keys().next().value!);
  return volume;
}
