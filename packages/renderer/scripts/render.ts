// npm run render -- (--volume FILE | --dataset ID) --params PARAMS.json [--params ...] --mode dvr|ir|both
//                   --out OUT.png [--width 512 --height 512] [--jitter SEED] [--datasets DIR]
// Renders in Debian's Chromium on SwiftShader and writes PNG files, one browser for all parameter files
// (packages/renderer/README.md, "Headless"). FILE is anything the importers read (raw, NRRD, NIfTI, VTI, MetaImage,
// legacy VTK); ID a catalogue id or a built-in "synthetic:<kind>[?size=N]", catalogue ids looked up in --datasets
// (default "datasets" in the working directory, which `npm run` makes the repository root). PARAMS.json is
// RenderParams of any version (migrated). With several parameter files, --out is a folder, or a name containing
// {name} (the parameter file's name without .json).
import { mkdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { basename, dirname, join, resolve } from "node:path";
import { parseArgs } from "node:util";
import { RenderParamsMigrationError, migrateRenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import { importVolumeFile } from "@volumevisual/volume/node";
import { syntheticFromId } from "../src/synthetic/volumes.ts";
import { createHeadlessRenderer, type HeadlessMode, type RenderSource } from "../src/headless/index.ts";
import { loadCatalogueVolume } from "../src/headless/catalogue.ts";

const USAGE = `usage: npm run render -- (--volume FILE | --dataset ID) --params PARAMS.json [--params ...]
                         --mode dvr|ir|both --out OUT.png [--width 512 --height 512] [--jitter SEED]
                         [--datasets DIR]`;

class UsageError extends Error {}

function fail(message: string): never {
  throw new UsageError(message);
}

async function main(argv: string[]): Promise<void> {
  const { values } = parseArgs({
    args: argv,
    options: {
      volume: { type: "string" },
      dataset: { type: "string" },
      params: { type: "string", multiple: true },
      mode: { type: "string", default: "dvr" },
      out: { type: "string" },
      width: { type: "string", default: "512" },
      height: { type: "string", default: "512" },
      jitter: { type: "string" },
      datasets: { type: "string", default: "datasets" },
      help: { type: "boolean", short: "h" },
    },
    strict: true,
  });
  if (values.help) {
    console.log(USAGE);
    return;
  }
  const mode = values.mode as HeadlessMode;
  if (!["dvr", "ir", "both"].includes(mode)) fail(`--mode must be dvr, ir or both, not "${values.mode}"`);
  const paramFiles = values.params ?? fail("give at least one --params PARAMS.json");
  const out = values.out ?? fail("give --out OUT.png");
  if (values.volume && values.dataset) fail("give --volume or --dataset, not both");
  const width = Number(values.width);
  const height = Number(values.height);
  for (const [name, v] of [
    ["width", width],
    ["height", height],
  ] as const) {
    if (!Number.isInteger(v) || v < 16 || v > 4096) fail(`--${name} must be a whole number from 16 to 4096`);
  }
  const jitterSeed = values.jitter === undefined ? null : Number(values.jitter);
  if (jitterSeed !== null && !Number.isInteger(jitterSeed)) fail("--jitter must be a whole number");

  let volume: Volume | null = null;
  if (values.volume) {
    const started = Date.now();
    process.stderr.write(`reading ${values.volume}...\n`);
    volume = await importVolumeFile(values.volume);
    process.stderr.write(
      `  ${volume.dims.join(" x ")} ${volume.type}, spacing ${volume.spacing.join(" x ")}, values ${volume.range.join(" to ")} (${Date.now() - started} ms)\n`,
    );
  }
  const catalogueRoot = resolve(values.datasets);
  const datasetVolume = async (id: string, variable?: string): Promise<Volume> =>
    syntheticFromId(id) ?? (await loadCatalogueVolume(catalogueRoot, id, variable));

  const outputs = outputNames(paramFiles, out);
  const renderer = await createHeadlessRenderer({
    width,
    height,
    jitterSeed,
    resolveDataset: datasetVolume,
  });
  try {
    for (const [i, file] of paramFiles.entries()) {
      let raw: unknown;
      try {
        raw = JSON.parse(readFileSync(file, "utf8"));
      } catch (err) {
        fail(`${file}: ${err instanceof Error ? err.message : String(err)}`);
      }
      const datasetId = values.dataset ?? datasetIdOf(raw);
      let source: RenderSource;
      let range: readonly [number, number] | undefined;
      if (volume) {
        source = { volume };
        range = volume.range;
      } else if (datasetId) {
        const v = await datasetVolume(datasetId);
        source = { volume: v };
        range = v.range;
      } else {
        fail(`${file}: give --volume or --dataset (the parameters name no data set)`);
      }
      let params;
      try {
        params = migrateRenderParams(raw, range ? { valueRange: range } : {});
      } catch (err) {
        if (err instanceof RenderParamsMigrationError) fail(`${file}: ${err.message}`);
        throw err;
      }
      const started = Date.now();
      const png = await renderer.render(params, source, mode);
      const target = outputs[i]!;
      mkdirSync(dirname(target), { recursive: true });
      writeFileSync(target, png);
      process.stderr.write(`${file} -> ${target} (${Date.now() - started} ms)\n`);
    }
  } finally {
    await renderer.close();
  }
}

function datasetIdOf(raw: unknown): string | undefined {
  const dataset = (raw as { dataset?: unknown } | null)?.dataset;
  if (typeof dataset === "string") return undefined;
  const id = (dataset as { id?: unknown } | undefined)?.id;
  return typeof id === "string" ? id : undefined;
}

function outputNames(paramFiles: string[], out: string): string[] {
  const name = (f: string) => basename(f).replace(/\.json$/i, "");
  if (out.includes("{name}")) return paramFiles.map((f) => out.replaceAll("{name}", name(f)));
  let isDir = out.endsWith("/");
  try {
    isDir ||= statSync(out).isDirectory();
  } catch {
    // does not exist yet
  }
  if (isDir) return paramFiles.map((f) => join(out, `${name(f)}.png`));
  if (paramFiles.length > 1) fail("with several --params, --out must be a folder or contain {name}");
  return [out];
}

main(process.argv.slice(2)).catch((err: unknown) => {
  if (err instanceof UsageError) {
    console.error(`render: ${err.message}\n${USAGE}`);
    process.exit(2);
  }
  console.error(`render: ${err instanceof Error ? err.message : String(err)}`);
  process.exit(1);
});
