// The course volumes of one app: where they are kept (DATA_DIR/course-volumes: `store/` behind the storage
// interface, laid out as a data set catalogue root; `builds/` the build pipeline's outputs; `uploads/` the
// unfinished resumable uploads; `staging/` a file being checked by the importer), their build coordinator (the
// catalogue's own BuildCoordinator, on this root), and the lookups that keep each course's volumes to that course.
// One per app context, shared by the data set routes, the upload and the render routes.
import { readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { type CataloguePaths, type Catalogue } from "@volumevisual/datasets";
import {
  DATASET_MANIFEST_VERSION,
  DatasetEntrySchema,
  isCourseVolumeId,
  type DatasetEntry,
} from "@volumevisual/quiz-schema";
import type { AppContext } from "../context.ts";
import { BuildCoordinator } from "../datasets/builder.ts";
import { repoRoot } from "../db/migrations.ts";
import type { Db } from "../db/client.ts";
import { fileVolumeStorage, type VolumeStorage } from "./storage.ts";

export interface CourseVolumeService {
  readonly storage: VolumeStorage;
  /** The catalogue root (the store's local folder) and the build outputs' folder. */
  readonly paths: CataloguePaths;
  readonly uploadsDir: string;
  readonly stagingDir: string;
  readonly quotaBytes: number;
  coordinator(): BuildCoordinator;
  /** The entry of a ready volume of `courseId`; null for another course's, an unfinished one, or none. */
  entry(courseId: string | null, id: string): Promise<DatasetEntry | null>;
  /** The ready volumes of a course, newest first. */
  entries(courseId: string): Promise<DatasetEntry[]>;
  /** A catalogue of just these entries on the course volumes' root (what the data set routes and builds take). */
  catalogueOf(entries: DatasetEntry[]): Catalogue;
}

export const catalogueKey = (id: string) => `catalogue/${id}.json`;
export const volumePrefix = (id: string) => `volumes/${id}/`;

/** Reads a stored catalogue entry (null when missing or invalid: it is written last, so it is whole once there). */
async function readEntry(root: string, id: string): Promise<DatasetEntry | null> {
  try {
    const parsed = DatasetEntrySchema.safeParse(JSON.parse(await readFile(resolve(root, catalogueKey(id)), "utf8")));
    return parsed.success ? parsed.data : null;
  } catch {
    return null;
  }
}

const services = new WeakMap<AppContext, CourseVolumeService>();

export function courseVolumesDir(config: Pick<AppContext["config"], "DATA_DIR">): string {
  return resolve(repoRoot, config.DATA_DIR, "course-volumes");
}

/** The catalogue root of every course's volumes (catalogue/ and volumes/), for the headless renderers. */
export function courseVolumesRoot(config: Pick<AppContext["config"], "DATA_DIR">): string {
  return resolve(courseVolumesDir(config), "store");
}

/** Whether `courseId` holds a ready volume `id` (the grader's and renderers' check before they read one). */
export async function courseOwnsVolume(db: Db, courseId: string, id: string): Promise<boolean> {
  const row = await db.courseVolume.findFirst({ where: { id, courseId, state: "ready" }, select: { id: true } });
  return row !== null;
}

export function courseVolumeService(ctx: AppContext): CourseVolumeService {
  const known = services.get(ctx);
  if (known) return known;
  const dir = courseVolumesDir(ctx.config);
  const storage = fileVolumeStorage(courseVolumesRoot(ctx.config));
  const paths: CataloguePaths = { root: storage.localRoot, cache: resolve(dir, "builds") };
  const catalogueOf = (entries: DatasetEntry[]): Catalogue => {
    const byId = new Map(entries.map((e) => [e.id, e]));
    return {
      paths,
      manifest: { version: DATASET_MANIFEST_VERSION, datasets: entries },
      get: (id) => byId.get(id),
      fileOf: (v) => resolve(paths.root, "volumes", v.file),
    };
  };
  let coordinator: BuildCoordinator | null = null;
  const service: CourseVolumeService = {
    storage,
    paths,
    uploadsDir: resolve(dir, "uploads"),
    stagingDir: resolve(dir, "staging"),
    quotaBytes: Math.round(ctx.config.COURSE_VOLUME_QUOTA_MB * 1024 * 1024),
    coordinator() {
      if (!coordinator) {
        // The coordinator uses its catalogue for the paths only; each build's child process reads the entries.
        const made = new BuildCoordinator({ catalogue: catalogueOf([]), log: ctx.log });
        ctx.onClose(() => made.close());
        coordinator = made;
      }
      return coordinator;
    },
    async entry(courseId, id) {
      if (!courseId || !isCourseVolumeId(id)) return null;
      if (!(await courseOwnsVolume(ctx.db(), courseId, id))) return null;
      return readEntry(paths.root, id);
    },
    async entries(courseId) {
      const rows = await ctx.db().courseVolume.findMany({
        where: { courseId, state: "ready" },
        orderBy: { createdAt: "desc" },
        select: { id: true },
      });
      const entries = await Promise.all(rows.map((r) => readEntry(paths.root, r.id)));
      return entries.filter((e): e is DatasetEntry => e !== null);
    },
    catalogueOf,
  };
  services.set(ctx, service);
  return service;
}
