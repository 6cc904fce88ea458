// A data set's volume by id from a loaded catalogue, in Node (the preview command).
import type { Volume } from "@volumevisual/volume";
import { importVolumeFile } from "@volumevisual/volume/node";
import { datasetVariable } from "@volumevisual/quiz-schema";
import { CatalogueError, type Catalogue } from "./catalogue.ts";

export async function loadDatasetVolume(c: Catalogue, id: string, variable?: string): Promise<Volume> {
  const entry = c.get(id);
  if (!entry) throw new CatalogueError(`no data set "${id}" in the catalogue`);
  const v = datasetVariable(entry, variable);
  if (!v)
    throw new CatalogueError(
      `data set "${id}" has no variable "${variable ?? ""}" (it has ${entry.variables.map((x) => x.id).join(", ")})`,
    );
  return importVolumeFile(c.fileOf(v));
}
