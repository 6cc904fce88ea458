// Unfinished uploads do not stay: an upload still unfinished a day after it began is removed with its row (the
// quota it held is given back), and so is a file in the uploads folder that no row names (a crash between the
// upload's start and its row). The clock is a parameter, so a test moves it instead of waiting a day.
import { readdir, stat } from "node:fs/promises";
import { join } from "node:path";
import type { Db } from "../db/client.ts";
import type { Logger } from "../logger.ts";
import type { CourseVolumeService } from "./service.ts";
import { removeVolumeFiles } from "./volumes.ts";

export const UNFINISHED_UPLOAD_MS = 24 * 60 * 60 * 1000;
/** How often the server sweeps. */
export const SWEEP_EVERY_MS = 60 * 60 * 1000;

export async function sweepUnfinishedUploads(db: Db, service: CourseVolumeService, now: Date): Promise<string[]> {
  const before = new Date(now.getTime() - UNFINISHED_UPLOAD_MS);
  const stale = await db.courseVolume.findMany({
    where: { state: "uploading", createdAt: { lt: before } },
    select: { id: true },
  });
  for (const { id } of stale) {
    await db.courseVolume.deleteMany({ where: { id, state: "uploading" } });
    await removeVolumeFiles(service, id);
  }
  const swept = stale.map((r) => r.id);
  const names = await readdir(service.uploadsDir).catch(() => [] as string[]);
  const ids = [...new Set(names.map((n) => n.replace(/\.json$/, "")))];
  if (ids.length) {
    const rows = await db.courseVolume.findMany({ where: { id: { in: ids } }, select: { id: true } });
    const named = new Set(rows.map((r) => r.id));
    for (const id of ids) {
      if (named.has(id)) continue;
      const info = await stat(join(service.uploadsDir, id)).catch(() => null);
      if (info && info.mtime > before) continue;
      await removeVolumeFiles(service, id);
      swept.push(id);
    }
  }
  return swept;
}

/** Sweeps now and then every hour until the server closes. */
export function startUploadSweeper(db: () => Db, service: CourseVolumeService, log: Logger): () => void {
  const run = () =>
    // db() throws while the server is still starting (migrations): a failed sweep, not a crash.
    void Promise.resolve()
      .then(() => sweepUnfinishedUploads(db(), service, new Date()))
      .then((swept) => {
        if (swept.length)
          log.info({ swept: swept.length }, "course volumes: removed unfinished uploads older than a day");
      })
      .catch((err: unknown) => log.warn({ err }, "course volumes: the sweep of unfinished uploads failed"));
  const first = setTimeout(run, 5000);
  const timer = setInterval(run, SWEEP_EVERY_MS);
  first.unref();
  timer.unref();
  return () => {
    clearTimeout(first);
    clearInterval(timer);
  };
}
