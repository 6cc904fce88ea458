// `npm run datasets -- import FILE [--dims X,Y,Z --type T --endian E --spacing SX,SY,SZ] [--id ID]`: reads any
// volume file, or a zip of the files of one volume (import-source.ts), and reports what it holds; with --id it
// also adds the volume to the catalogue (datasets/volumes and datasets/catalogue/<id>.json), ready for `build`.
import { parseArgs } from "node:util";
import { histogram, moments } from "@volumevisual/volume";
import { DatasetIdSchema } from "@volumevisual/quiz-schema";
import { importOptions, importOptionSpecs, UsageError } from "../cli/args.ts";
import { formatBytes, formatCount, formatTable } from "../cli/table.ts";
import { shipVolume } from "../authoring/ship.ts";
import { readImportSource } from "./import-source.ts";
import { cataloguePaths } from "../paths.ts";

export const importUsage =
  "import FILE [--dims X,Y,Z --type T --endian little|big --spacing SX,SY,SZ] [--id ID [--variable V --name NAME --title TITLE --domain medical|scientific]]";

const SPARK = " ▁▂▃▄▅▆▇█";

/** The histogram as one line of block characters (log counts), to see at a glance what the file holds. */
function sparkline(counts: number[], width = 48): string {
  const per = counts.length / width;
  const cols = Array.from({ length: width }, (_, i) =>
    counts.slice(Math.floor(i * per), Math.floor((i + 1) * per)).reduce((a, b) => a + b, 0),
  );
  const logs = cols.map((c) => Math.log1p(c));
  const top = Math.max(...logs) || 1;
  return logs.map((l) => SPARK[Math.round((l / top) * (SPARK.length - 1))]).join("");
}

export async function importCommand(argv: string[]): Promise<void> {
  const { values, positionals } = parseArgs({
    args: argv,
    allowPositionals: true,
    options: {
      ...importOptionSpecs,
      id: { type: "string" },
      variable: { type: "string" },
      name: { type: "string" },
      title: { type: "string" },
      domain: { type: "string" },
      root: { type: "string" },
    },
  });
  const [file, ...extra] = positionals;
  if (!file || extra.length) throw new UsageError(`usage: ${importUsage}`);
  if (values.id !== undefined && !DatasetIdSchema.safeParse(values.id).success)
    throw new UsageError(`--id must be lower-case words joined by "-", like "mri-head", got "${values.id}"`);
  if (values.domain !== undefined && values.domain !== "medical" && values.domain !== "scientific")
    throw new UsageError(`--domain must be medical or scientific, got "${values.domain}"`);
  const started = performance.now();
  const { volume, format, notes } = await readImportSource(file, importOptions(values));
  const ms = performance.now() - started;
  const { mean, std } = moments(volume);
  const h = histogram(volume, 256);
  process.stdout.write(
    formatTable(
      ["file", "format", "dims", "type", "spacing", "origin", "range", "mean ± sd", "read"],
      [
        [
          file,
          format,
          volume.dims.join("x"),
          volume.type,
          volume.spacing.map((s) => Number(s.toPrecision(6))).join(" "),
          volume.origin.map((s) => Number(s.toPrecision(6))).join(" "),
          `${Number(volume.range[0].toPrecision(6))} .. ${Number(volume.range[1].toPrecision(6))}`,
          `${mean.toPrecision(4)} ± ${std.toPrecision(3)}`,
          `${ms.toFixed(0)} ms`,
        ],
      ],
    ) +
      `\nhistogram (log)  ${sparkline(h.counts)}\n${formatCount(volume.data.length)} voxels${h.nonFinite ? `, ${formatCount(h.nonFinite)} not finite` : ""}\n` +
      notes.map((n) => `note: ${n}\n`).join(""),
  );
  if (values.id === undefined) return;
  const shipped = await shipVolume(cataloguePaths(values.root ? { root: values.root } : {}), {
    id: values.id,
    variable: values.variable ?? "value",
    source: file,
    volume,
    ...(values.name ? { variableName: values.name } : {}),
    ...(values.title ? { title: values.title } : {}),
    ...(values.domain === "medical" || values.domain === "scientific" ? { domain: values.domain } : {}),
  });
  process.stdout.write(
    `${shipped.created ? "added" : "updated"} catalogue/${values.id}.json; volumes/${shipped.file} (${formatBytes(shipped.bytes)}, ${shipped.kept ? "kept as published" : "gzip NRRD"})\n` +
      (shipped.created
        ? `edit catalogue/${values.id}.json (title, description, credit, defaults), then run: npm run datasets -- build ${values.id}\n`
        : ""),
  );
}
