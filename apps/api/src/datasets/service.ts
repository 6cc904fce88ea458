// The data set service behind /api/datasets: the validated catalogue (loaded once), the build coordinator, and the
// views the routes answer with. Created once per app; the background build starts with it when DATASETS_PREBUILD
// is on, and its child processes stop when the server closes.
import { resolve } from "node:path";
import {
  cataloguePaths,
  loadCatalogue,
  selectTargets,
  upToDateRecord,
  DEFAULT_BUILD_OPTIONS,
  type BuildRecord,
  type BuildTarget,
  type Catalogue,
} from "@volumevisual/datasets";
import type { DatasetEntry, DatasetVariable } from "@volumevisual/quiz-schema";
import type { AppContext } from "../context.ts";
import { repoRoot } from "../db/migrations.ts";
import { BuildCoordinator, type BuildCoordinatorOptions } from "./builder.ts";
import { catalogueRoot } from "./catalogue-root.ts";

export interface DatasetService {
  catalogue(): Promise<Catalogue>;
  coordinator(): Promise<BuildCoordinator>;
  target(entry: DatasetEntry, variable: DatasetVariable): BuildTarget;
  /** The cached build if it is up to date (never starts one). */
  cachedBuild(catalogue: Catalogue, target: BuildTarget): Promise<BuildRecord | null>;
}

export function createDatasetService(
  ctx: AppContext,
  over: Partial<Pick<BuildCoordinatorOptions, "command">> = {},
): DatasetService {
  const dataDir = resolve(repoRoot, ctx.config.DATA_DIR);
  const paths = cataloguePaths({ root: catalogueRoot(ctx.config.DATASETS_ROOT), cache: resolve(dataDir, "datasets") });
  let loading: Promise<Catalogue> | null = null;
  let builder: Promise<BuildCoordinator> | null = null;
  const catalogue = () => {
    loading ??= loadCatalogue(paths).catch((err: unknown) => {
      loading = null;
      ctx.log.error({ err }, "the data set catalogue does not load");
      throw err;
    });
    return loading;
  };
  const coordinator = () => {
    builder ??= catalogue().then((c) => {
      const b = new BuildCoordinator({ catalogue: c, log: ctx.log, ...over });
      ctx.onClose(() => b.close());
      return b;
    });
    return builder;
  };
  const prebuild = ctx.config.DATASETS_PREBUILD
    ? ctx.config.DATASETS_PREBUILD === "on"
    : ctx.config.NODE_ENV !== "test";
  if (prebuild) {
    // After the server is up: never in the way of start-up or /readyz.
    setTimeout(() => {
      void Promise.all([catalogue(), coordinator()])
        .then(([c, b]) => b.enqueueOutOfDate(selectTargets(c, [])))
        .catch(() => undefined);
    }, 2000).unref();
  }
  return {
    catalogue,
    coordinator,
    target: (entry, variable) => ({ entry, variable }),
    cachedBuild: (c, t) => upToDateRecord(c, t, DEFAULT_BUILD_OPTIONS),
  };
}
