// The data set catalogue over HTTP (ARCHITECTURE.md, "Volume data and the data set catalogue"). Volumes are the
// shipped files; everything derived (statistics, similarity maps, meshes) comes from the build cache and is built
// on first request when it is not there yet: the request waits up to WAIT_MS for it, then answers 503 with
// Retry-After and the build's progress. Every route is declared with defineRoute, its replies typed by the shared
// schemas of @volumevisual/quiz-schema (api/datasets.ts); the files are binary bodies the handler streams.
//   GET /api/datasets                                         the catalogue, with build state per variable
//   GET /api/datasets/status                                  the background build: queued, building, failed
//   GET /api/datasets/:id                                     one data set
//   GET /api/datasets/:id/variables/:variable/volume          the shipped volume file (NRRD, VTI or NIfTI)
//   GET /api/datasets/:id/variables/:variable/render-params   the defaults as complete RenderParams
//   GET /api/datasets/:id/variables/:variable/stats.json      histogram (256 bins) and gradient statistics
//   GET /api/datasets/:id/variables/:variable/similarity.json the isosurface similarity map and representatives
//   GET /api/datasets/:id/variables/:variable/similarity.png  the map as a picture
//   GET /api/datasets/:id/variables/:variable/meshes/:index   representative isosurface `index` (VVM2 binary)
//   GET /api/datasets/:id/variables/:variable/meshes/:index/coarse  its coarse level of detail (VVM2), when it has one
// Files carry strong ETags (content hashes) and are sent gzip-compressed to clients that accept it; the JSON views
// carry content ETags too.
import { resolve } from "node:path";
import {
  DatasetBuildStatusSchema,
  DatasetCatalogueSchema,
  DatasetSimilaritySchema,
  DatasetStatsSchema,
  DatasetViewSchema,
  RenderParamsSchema,
  datasetRenderParams,
  datasetVariable,
  isCourseVolumeId,
  type DatasetEntry,
  type DatasetVariable,
} from "@volumevisual/quiz-schema";
import { variableCacheDir, type BuildRecord, type Catalogue } from "@volumevisual/datasets";
import { Router, type Request, type Response } from "express";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { courseVolumeService } from "../course-volumes/service.ts";
import { BuildFailedError, type BuildCoordinator } from "../datasets/builder.ts";
import { sendFile } from "../datasets/serve-file.ts";
import { createDatasetService, type DatasetService } from "../datasets/service.ts";
import { datasetView, variableView, volumeFileName } from "../datasets/views.ts";
import { defineRoute } from "../http/api-route.ts";
import { HttpError, notFound } from "../http/errors.ts";

/** How long a request waits for an output that is being built before it gets a 503 with progress. */
export const WAIT_MS = 25_000;

// Ids are checked by the handlers (a 404 that names what exists), not by the schemas.
const Dataset = z.object({ id: z.string() });
const Variable = Dataset.extend({ variable: z.string() });
const Mesh = Variable.extend({ index: z.string() });

/** A mesh's number in the path: digits only, so no other file of the build can be named through it. */
function meshIndex(text: string): number {
  const index = Number(text);
  if (!/^\d+$/.test(text) || !Number.isSafeInteger(index))
    throw notFound(`No mesh "${text}": meshes are numbered from 0.`);
  return index;
}

export function datasetRoutes(
  ctx: AppContext,
  service: DatasetService = createDatasetService(ctx),
  waitMs = WAIT_MS,
): Router {
  const router = Router();
  const done = { status: 200 as const, body: undefined };
  // Volumes shared to a course (course-volumes/) are data sets of that course alone: "course-" ids are looked up
  // there, for the caller's session course, and are "not found" to everyone else (their existence is not told).
  const courseVolumes = courseVolumeService(ctx);

  interface Found {
    catalogue: Catalogue;
    entry: DatasetEntry;
    variable: DatasetVariable;
    coordinator: () => Promise<BuildCoordinator>;
  }

  async function findEntry(id: string, auth: Auth | null) {
    if (isCourseVolumeId(id)) {
      const entry = await courseVolumes.entry(auth?.courseId ?? null, id);
      if (!entry)
        throw notFound(
          `No data set "${id}" in your course: a volume shared to a course is for that course's members only. GET /api/datasets lists the ones you can open.`,
        );
      return {
        catalogue: courseVolumes.catalogueOf([entry]),
        entry,
        coordinator: () => Promise.resolve(courseVolumes.coordinator()),
      };
    }
    const catalogue = await service.catalogue();
    const entry = catalogue.get(id);
    if (!entry) throw notFound(`No data set "${id}". GET /api/datasets lists them.`);
    return { catalogue, entry, coordinator: () => service.coordinator() };
  }

  async function find(id: string, variableId: string | undefined, auth: Auth | null): Promise<Found> {
    const { catalogue, entry, coordinator } = await findEntry(id, auth);
    const variable = datasetVariable(entry, variableId);
    if (!variable)
      throw notFound(
        `Data set "${id}" has no variable "${variableId ?? ""}"; it has ${entry.variables.map((v) => v.id).join(", ")}.`,
      );
    return { catalogue, entry, variable, coordinator };
  }

  async function view(
    catalogue: Catalogue,
    entry: DatasetEntry,
    getCoordinator: () => Promise<BuildCoordinator> = () => service.coordinator(),
  ) {
    const coordinator = await getCoordinator();
    const variables = await Promise.all(
      entry.variables.map(async (v) => {
        const target = service.target(entry, v);
        return variableView(entry, v, await service.cachedBuild(catalogue, target), coordinator.status(target));
      }),
    );
    const shown = datasetView(entry, variables);
    return isCourseVolumeId(entry.id) ? { ...shown, courseVolume: true as const } : shown;
  }

  /** The up-to-date build, waiting for it if needed; null after answering 503 (still building) itself. */
  async function built(
    res: Response,
    params: { id: string; variable: string },
    auth: Auth | null,
  ): Promise<{ record: BuildRecord; dir: string } | null> {
    const { catalogue, entry, variable, coordinator: getCoordinator } = await find(params.id, params.variable, auth);
    const target = service.target(entry, variable);
    const dir = variableCacheDir(catalogue.paths, entry.id, variable.id);
    const cached = await service.cachedBuild(catalogue, target);
    if (cached) return { record: cached, dir };
    const coordinator = await getCoordinator();
    let timer: NodeJS.Timeout | undefined;
    const timeout = new Promise<null>((finish) => (timer = setTimeout(() => finish(null), waitMs)));
    try {
      const record = await Promise.race([coordinator.ensure(target), timeout]);
      if (record) return { record, dir };
    } catch (err) {
      if (err instanceof BuildFailedError)
        throw new HttpError(500, "build_failed", `Building ${entry.id}/${variable.id} failed: ${err.message}`);
      throw err;
    } finally {
      clearTimeout(timer);
    }
    const status = coordinator.status(target);
    const percent = Math.round((status?.fraction ?? 0) * 100);
    res.setHeader("Retry-After", "5");
    res.status(503).json({
      error: {
        code: "building",
        message: `${entry.title} (${variable.name}) is being prepared: ${status?.state === "queued" ? "waiting for its turn" : `${status?.stage ?? "starting"}, ${percent}% done`}. Try again in a few seconds.`,
      },
      build: { state: status?.state ?? "queued", stage: status?.stage ?? null, fraction: status?.fraction ?? 0 },
    });
    return null;
  }

  async function sendBuilt(
    req: Request,
    res: Response,
    params: z.output<typeof Variable>,
    name: string,
    auth: Auth | null,
  ) {
    const b = await built(res, params, auth);
    if (!b) return done;
    const file = b.record.files[name];
    if (!file) throw notFound(`This build has no ${name}.`);
    await sendFile(req, res, { path: resolve(b.dir, name), ...file, private: isCourseVolumeId(params.id) });
    return done;
  }

  const file = (path: string, summary: string, name: string, body: { binary: string; schema?: z.ZodType }) =>
    defineRoute(ctx, router, {
      method: "get",
      path: `/datasets/:id/variables/:variable/${path}`,
      tag: "datasets",
      summary,
      description: "Built on first request; while it is being built, 503 with Retry-After and the build's progress.",
      access: "public",
      params: Variable,
      responses: { 200: body },
      errors: [404, 500],
      etag: true,
      handler: ({ req, res, params, auth }) => sendBuilt(req, res, params, name, auth),
    });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets",
    tag: "datasets",
    summary: "The data set catalogue, with each variable's files and the state of its build",
    description:
      "The shipped catalogue, then the volumes shared to the caller's course (marked `courseVolume`), newest first.",
    access: "public",
    responses: { 200: DatasetCatalogueSchema },
    etag: true,
    handler: async ({ auth }) => {
      const catalogue = await service.catalogue();
      const datasets = await Promise.all(catalogue.manifest.datasets.map((entry) => view(catalogue, entry)));
      if (auth) {
        const shared = await courseVolumes.entries(auth.courseId);
        const own = courseVolumes.catalogueOf(shared);
        const coordinator = () => Promise.resolve(courseVolumes.coordinator());
        datasets.push(...(await Promise.all(shared.map((entry) => view(own, entry, coordinator)))));
      }
      return { status: 200 as const, body: { version: catalogue.manifest.version, datasets } };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/status",
    tag: "datasets",
    summary: "The background build of derived outputs: queued, building, built, failed",
    access: "public",
    responses: { 200: DatasetBuildStatusSchema },
    etag: true,
    handler: async () => ({ status: 200 as const, body: (await service.coordinator()).overview() }),
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/:id",
    tag: "datasets",
    summary: "One data set",
    access: "public",
    params: Dataset,
    responses: { 200: DatasetViewSchema },
    errors: [404],
    etag: true,
    handler: async ({ params, auth }) => {
      const { catalogue, entry, coordinator } = await findEntry(params.id, auth);
      return { status: 200 as const, body: await view(catalogue, entry, coordinator) };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/:id/variables/:variable/volume",
    tag: "datasets",
    summary: "The shipped volume file (NRRD, VTI or NIfTI), to give to importVolume under the listing's fileName",
    access: "public",
    params: Variable,
    responses: { 200: { binary: "application/octet-stream" } },
    errors: [404],
    etag: true,
    handler: async ({ req, res, params, auth }) => {
      const { catalogue, entry, variable } = await find(params.id, params.variable, auth);
      await sendFile(req, res, {
        path: catalogue.fileOf(variable),
        sha256: variable.fileSha256,
        bytes: variable.fileBytes,
        contentType: "application/octet-stream",
        gzip: false,
        downloadName: volumeFileName(entry, variable),
        private: isCourseVolumeId(entry.id),
      });
      return done;
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/:id/variables/:variable/render-params",
    tag: "datasets",
    summary: "The data set's defaults for this variable, as complete RenderParams",
    access: "public",
    params: Variable,
    responses: { 200: RenderParamsSchema },
    errors: [404],
    etag: true,
    handler: async ({ params, auth }) => {
      const { entry, variable } = await find(params.id, params.variable, auth);
      return { status: 200 as const, body: datasetRenderParams(entry, variable.id) };
    },
  });

  file("stats.json", "The value histogram (256 bins) and gradient statistics", "stats.json.gz", {
    binary: "application/json",
    schema: DatasetStatsSchema,
  });
  file("similarity.json", "The isosurface similarity map and its representatives", "similarity.json.gz", {
    binary: "application/json",
    schema: DatasetSimilaritySchema,
  });
  file("similarity.png", "The isosurface similarity map as a picture", "similarity.png", { binary: "image/png" });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/:id/variables/:variable/meshes/:index",
    tag: "datasets",
    summary: "Representative isosurface `index` (VVM2, in ascending isovalue order), built on first request",
    access: "public",
    params: Mesh,
    responses: { 200: { binary: "application/vnd.volumevisual.mesh" } },
    errors: [404, 500],
    etag: true,
    handler: async ({ req, res, params, auth }) =>
      sendBuilt(req, res, params, `meshes/${meshIndex(params.index)}.vvm2.gz`, auth),
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/datasets/:id/variables/:variable/meshes/:index/coarse",
    tag: "datasets",
    summary: "Representative isosurface `index` simplified to a triangle budget (VVM2), shown before the full mesh",
    description: "Only meshes over the budget have one (the listing's `coarse`); 404 for the others.",
    access: "public",
    params: Mesh,
    responses: { 200: { binary: "application/vnd.volumevisual.mesh" } },
    errors: [404, 500],
    etag: true,
    handler: async ({ req, res, params, auth }) =>
      sendBuilt(req, res, params, `meshes/${meshIndex(params.index)}.coarse.vvm2.gz`, auth),
  });

  return router;
}
