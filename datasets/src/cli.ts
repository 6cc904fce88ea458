// `npm run datasets -- <command>`: the data set command line. Errors end it with one line naming what is wrong
// (exit 1), usage mistakes with the usage (exit 2).
import { isVolumeError } from "@volumevisual/volume";
import { UnknownDatasetError } from "./build/build-catalogue.ts";
import { CatalogueError } from "./catalogue.ts";
import { UsageError } from "./cli/args.ts";
import { buildCommand, buildUsage } from "./commands/build.ts";
import { galleryCommand, galleryUsage } from "./commands/gallery.ts";
import { importCommand, importUsage } from "./commands/import.ts";
import { isosurfaceCommand, isosurfaceUsage } from "./commands/isosurface.ts";
import { listCommand } from "./commands/list.ts";
import { previewCommand, previewUsage } from "./commands/preview.ts";
import { readmeCommand } from "./commands/readme.ts";
import { similarityCommand, similarityUsage } from "./commands/similarity.ts";

const USAGE = `usage: npm run datasets -- <command>
  ${buildUsage}
  ${importUsage}
  ${isosurfaceUsage}
  ${similarityUsage}
  ${previewUsage}
  ${galleryUsage}
  list
  readme`;

async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  switch (command) {
    case "build":
      return buildCommand(rest);
    case "import":
      await importCommand(rest);
      return 0;
    case "isosurface":
      await isosurfaceCommand(rest);
      return 0;
    case "similarity":
      await similarityCommand(rest);
      return 0;
    case "list":
      await listCommand(rest);
      return 0;
    case "preview":
      await previewCommand(rest);
      return 0;
    case "readme":
      await readmeCommand(rest);
      return 0;
    case "gallery":
      await galleryCommand(rest);
      return 0;
    case undefined:
    case "help":
    case "--help":
    case "-h":
      process.stdout.write(`${USAGE}\n`);
      return command === undefined ? 2 : 0;
    default:
      throw new UsageError(`unknown command "${command}"\n${USAGE}`);
  }
}

try {
  process.exitCode = await main(process.argv.slice(2));
} catch (err) {
  const known =
    err instanceof UsageError ||
    err instanceof CatalogueError ||
    err instanceof UnknownDatasetError ||
    isVolumeError(err);
  const message = err instanceof Error ? err.message : String(err);
  // parseArgs reports unknown or malformed options with ERR_PARSE_ARGS_* codes.
  const parseError =
    typeof err === "object" && err !== null && String((err as { code?: unknown }).code).startsWith("ERR_PARSE_ARGS");
  process.stderr.write(
    `datasets: ${known || parseError ? message : err instanceof Error ? (err.stack ?? message) : message}\n`,
  );
  process.exitCode = err instanceof UsageError || parseError ? 2 : 1;
}
