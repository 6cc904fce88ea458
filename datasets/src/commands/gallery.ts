// `npm run datasets -- gallery [ID...] [--size N]`: docs/defaults-gallery.md, one preview (preview.ts) per variable
// of every study data set, so that a change to a default (or to the renderer) that makes one look wrong shows in the
// diff of docs/gallery/*.png. With IDs, only those images are drawn again; the page always lists the whole set.
import { mkdir, writeFile } from "node:fs/promises";
import { resolve } from "node:path";
import { parseArgs } from "node:util";
import { datasetRenderParams, type DatasetEntry, type DatasetVariable } from "@volumevisual/quiz-schema";
import { CatalogueError, loadCatalogue } from "../catalogue.ts";
import { positiveInteger } from "../cli/args.ts";
import { cataloguePaths, datasetsRoot } from "../paths.ts";
import { renderPreview } from "./preview.ts";

export const galleryUsage = "gallery [ID...] [--size N]";

const docsDir = resolve(datasetsRoot, "..", "docs");

const imageName = (d: DatasetEntry, v: DatasetVariable) => `${d.id}${d.variables.length > 1 ? `-${v.id}` : ""}.png`;

export function renderGalleryPage(datasets: readonly DatasetEntry[], size: number): string {
  const lines = [
    "# Defaults gallery",
    "",
    "How every data set of the study set opens: its default direct volume rendering (left) and isosurface (right),",
    "drawn by the renderer's CPU reference from `datasets/catalogue/<id>.json`'s `defaults` (the variable's own",
    "defaults where it has them). A default that runs off the panel, hides its subject or turns muddy shows here, and",
    "in the diff of these images when a change causes it.",
    "",
    `Regenerate with \`npm run datasets -- gallery\` (all, ${size} px a panel, a few minutes on two cores) or`,
    "`npm run datasets -- gallery ID...` (only those images). `datasets/src/defaults.test.ts` checks what can be",
    "checked without looking: data that fills its grid stays inside the panel, the engine is jittered, the chest CT's",
    "air is clear and its bone opaque.",
    "",
  ];
  for (const d of datasets)
    for (const v of d.variables) {
      const name = d.variables.length > 1 ? `${d.title}: ${v.name}` : d.title;
      const p = datasetRenderParams(d, v.id);
      const notes = [
        `scale ${p.view.scale}`,
        p.view.projection,
        `sampling rate ${p.samplingRate}`,
        d.defaults.jitter ? "jittered" : null,
        `isovalue ${Number(p.isovalue.toPrecision(4))}`,
      ].filter(Boolean);
      lines.push(`## ${name} (\`${d.id}\`${d.variables.length > 1 ? `, \`${v.id}\`` : ""})`, "");
      lines.push(`![${name}: default DVR and isosurface](gallery/${imageName(d, v)})`, "");
      lines.push(notes.join(" · "), "");
    }
  return lines.join("\n");
}

export async function galleryCommand(argv: string[]): Promise<void> {
  const { values, positionals } = parseArgs({
    args: argv,
    allowPositionals: true,
    options: { size: { type: "string" } },
  });
  const size = positiveInteger("size", values.size, 200, 32, 512);
  const catalogue = await loadCatalogue(cataloguePaths());
  const study = catalogue.manifest.datasets.filter((d) => d.set === "study");
  for (const id of positionals)
    if (!study.some((d) => d.id === id)) throw new CatalogueError(`no data set "${id}" in the study set`);
  await mkdir(resolve(docsDir, "gallery"), { recursive: true });
  for (const d of study) {
    if (positionals.length > 0 && !positionals.includes(d.id)) continue;
    for (const v of d.variables) {
      const preview = await renderPreview(catalogue, d.id, v.id, size);
      await writeFile(resolve(docsDir, "gallery", imageName(d, v)), preview.png);
    }
  }
  await writeFile(resolve(docsDir, "defaults-gallery.md"), renderGalleryPage(study, size));
  process.stdout.write(`wrote docs/defaults-gallery.md and docs/gallery/ (${study.length} data sets)\n`);
}
