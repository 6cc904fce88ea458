// @volumevisual/datasets: the shipped catalogue (catalogue/<id>.json + volumes/) and its build pipeline, for Node.
// The CLI is src/cli.ts (`npm run datasets -- ...`). One public name a line.

// Where things are.
export type { CataloguePaths } from "./paths.ts";
export { catalogueDir, cataloguePaths, datasetsRoot, defaultCacheDir, variableCacheDir, volumesDir } from "./paths.ts";

// The validated catalogue.
export type { Catalogue } from "./catalogue.ts";
export { CatalogueError, loadCatalogue } from "./catalogue.ts";
export { loadDatasetVolume } from "./load-volume.ts";

// Build outputs: one folder per data set and variable, described by its build.json.
export type { BuildOptions, BuildRecord, BuiltFile, Representative } from "./build/record.ts";
export {
  BuildOptionsSchema,
  BuildRecordSchema,
  DEFAULT_BUILD_OPTIONS,
  PIPELINE_VERSION,
  buildStamp,
  readBuildRecord,
} from "./build/record.ts";
export type { BuildOutcome, BuildTarget } from "./build/build-catalogue.ts";
export { UnknownDatasetError, buildTargets, selectTargets, upToDateRecord } from "./build/build-catalogue.ts";
export type { BuildProgress, BuildStage } from "./build/pipeline.ts";
export { BuildError, buildVariable } from "./build/pipeline.ts";

/** The command line's entry file, for processes that run builds in a child (the API's background builder). */
export const cliPath: string = new URL("./cli.ts", import.meta.url).pathname;
