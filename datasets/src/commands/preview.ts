// `npm run datasets -- preview ID [--variable V] [--out FILE.png] [--size N]`: how a data set opens, as a PNG of
// its default direct volume rendering beside its default isosurface, drawn by the renderer's CPU reference (no
// browser needed). For tuning the defaults in catalogue/<id>.json.
import { writeFile } from "node:fs/promises";
import { parseArgs } from "node:util";
import {
  datasetRenderParams,
  datasetVariable,
  type DatasetEntry,
  type DatasetVariable,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { renderDvrReference, renderIsosurfaceReference } from "@volumevisual/renderer/core";
import { encodePng, marchingCubes } from "@volumevisual/volume";
import { CatalogueError, loadCatalogue, type Catalogue } from "../catalogue.ts";
import { positiveInteger, UsageError } from "../cli/args.ts";
import { progressBar } from "../cli/progress.ts";
import { loadDatasetVolume } from "../load-volume.ts";
import { cataloguePaths } from "../paths.ts";

export const previewUsage = "preview ID [--variable V] [--out FILE.png] [--size N]";

export async function previewCommand(argv: string[]): Promise<void> {
  const { values, positionals } = parseArgs({
    args: argv,
    allowPositionals: true,
    options: {
      variable: { type: "string" },
      out: { type: "string" },
      size: { type: "string" },
      root: { type: "string" },
    },
  });
  const [id, ...extra] = positionals;
  if (!id || extra.length) throw new UsageError(`usage: ${previewUsage}`);
  const size = positiveInteger("size", values.size, 256, 32, 1024);
  const catalogue = await loadCatalogue(cataloguePaths(values.root ? { root: values.root } : {}));
  const preview = await renderPreview(catalogue, id, values.variable, size);
  const out = values.out ?? `${id}${preview.entry.variables.length > 1 ? `-${preview.variable.id}` : ""}.png`;
  await writeFile(out, preview.png);
  process.stdout.write(
    `wrote ${out}: ${preview.entry.title} (${preview.variable.name}), DVR left, isosurface at ${preview.params.isovalue} right\n`,
  );
}

export interface Preview {
  entry: DatasetEntry;
  variable: DatasetVariable;
  params: RenderParams;
  /** DVR left, isosurface right, each size x size. */
  png: Uint8Array;
}

/** A data set's defaults as the study component opens it, drawn by the CPU reference renderers. */
export async function renderPreview(
  catalogue: Catalogue,
  id: string,
  variableId: string | undefined,
  size: number,
): Promise<Preview> {
  const entry = catalogue.get(id);
  if (!entry) throw new CatalogueError(`no data set "${id}" in the catalogue`);
  const variable = datasetVariable(entry, variableId);
  if (!variable) throw new CatalogueError(`data set "${id}" has no variable "${variableId ?? ""}"`);
  const params = datasetRenderParams(entry, variable.id);
  const volume = await loadDatasetVolume(catalogue, id, variable.id);
  const bar = progressBar(`preview ${id}${entry.variables.length > 1 ? `/${variable.id}` : ""}`);
  bar.update(0.05, "direct volume rendering");
  // As the study component draws it: jittered where the data set's defaults ask for it.
  const dvr = renderDvrReference(
    volume,
    params,
    { width: size, height: size },
    entry.defaults.jitter ? { jitterSeed: 1 } : {},
  );
  bar.update(0.7, "isosurface");
  const ir = renderIsosurfaceReference(volume, marchingCubes(volume, params.isovalue), params, {
    width: size,
    height: size,
  });
  const rgba = new Uint8Array(size * size * 8);
  for (let y = 0; y < size; y++) {
    rgba.set(dvr.pixels.subarray(y * size * 4, (y + 1) * size * 4), y * size * 8);
    rgba.set(ir.pixels.subarray(y * size * 4, (y + 1) * size * 4), y * size * 8 + size * 4);
  }
  const png = await encodePng(size * 2, size, rgba);
  bar.done();
  return { entry, variable, params, png };
}
