// A course's shared volumes in the database: the list with its quota, the quota check of a new upload (under the
// course's advisory lock, so two uploads at once cannot both squeeze under it), the published questions that use a
// volume, and delete (refused while one does).
import { randomBytes } from "node:crypto";
import { rm } from "node:fs/promises";
import { join, resolve } from "node:path";
import type { CourseVolume, CourseVolumeList, CourseVolumeUse } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { conflict, HttpError, notFound } from "../http/errors.ts";
import { catalogueKey, volumePrefix, type CourseVolumeService } from "./service.ts";

interface Row {
  id: string;
  title: string;
  description: string;
  fileName: string;
  bytes: bigint;
  state: "uploading" | "ready";
  dims: number[];
  voxelType: string | null;
  createdAt: Date;
  readyAt: Date | null;
}

export function newCourseVolumeId(): string {
  const alphabet = "0123456789abcdefghijklmnopqrstuvwxyz";
  return `course-${[...randomBytes(12)].map((b) => alphabet[b % 36]).join("")}`;
}

export const toCourseVolume = (row: Row): CourseVolume => ({
  id: row.id,
  title: row.title,
  description: row.description,
  fileName: row.fileName,
  bytes: Number(row.bytes),
  state: row.state,
  dims: row.dims.length === 3 ? [row.dims[0]!, row.dims[1]!, row.dims[2]!] : null,
  voxelType: row.voxelType,
  createdAt: row.createdAt.toISOString(),
  readyAt: row.readyAt?.toISOString() ?? null,
});

/** "2.4 MB": sizes in the messages people read. */
export function formatSize(n: number): string {
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  if (n < 1024 * 1024 * 1024) return `${(n / 1024 / 1024).toFixed(1)} MB`;
  return `${(n / 1024 / 1024 / 1024).toFixed(2)} GB`;
}

async function usedBytes(db: Pick<Db, "courseVolume">, courseId: string): Promise<number> {
  const sum = await db.courseVolume.aggregate({ where: { courseId }, _sum: { bytes: true } });
  return Number(sum._sum.bytes ?? 0n);
}

export async function listCourseVolumes(
  db: Db,
  service: CourseVolumeService,
  courseId: string,
): Promise<CourseVolumeList> {
  const rows = await db.courseVolume.findMany({ where: { courseId }, orderBy: { createdAt: "desc" } });
  return {
    volumes: rows.map(toCourseVolume),
    quota: { bytes: service.quotaBytes, usedBytes: rows.reduce((n, r) => n + Number(r.bytes), 0) },
  };
}

export interface NewUpload {
  id: string;
  courseId: string;
  userId: string;
  fileName: string;
  title: string;
  description: string;
  bytes: number;
}

/** Records a new upload if it fits what is left of the quota; 413 naming the sizes if it does not. */
export async function reserveUpload(db: Db, service: CourseVolumeService, upload: NewUpload): Promise<void> {
  await db.$transaction(async (tx) => {
    await tx.$executeRaw`SELECT pg_advisory_xact_lock(hashtext(${`course-volumes:${upload.courseId}`}))`;
    const used = await usedBytes(tx, upload.courseId);
    const left = Math.max(0, service.quotaBytes - used);
    if (upload.bytes > left)
      throw new HttpError(
        413,
        "quota_exceeded",
        `This file is ${formatSize(upload.bytes)}, and the course has ${formatSize(left)} left of its ${formatSize(service.quotaBytes)} for shared volumes. Delete a volume the course no longer uses, or share a smaller file (a cropped or downsampled volume).`,
      );
    await tx.courseVolume.create({
      data: {
        id: upload.id,
        courseId: upload.courseId,
        createdById: upload.userId,
        fileName: upload.fileName,
        title: upload.title,
        description: upload.description,
        bytes: BigInt(upload.bytes),
      },
    });
  });
}

interface QuestionLike {
  id?: unknown;
  scene?: { dataset?: { id?: unknown } };
}

/** The course's published questions (any version: attempts keep theirs, and the grader renders them) on `id`. */
export async function volumeUses(db: Db, courseId: string, id: string): Promise<CourseVolumeUse[]> {
  const versions = await db.quizVersion.findMany({
    where: { quiz: { courseId } },
    select: { quizId: true, content: true, quiz: { select: { title: true } } },
  });
  const uses = new Map<string, CourseVolumeUse>();
  for (const v of versions) {
    const questions = (v.content as { questions?: QuestionLike[] } | null)?.questions ?? [];
    for (const q of questions) {
      if (q.scene?.dataset?.id === id && typeof q.id === "string")
        uses.set(`${v.quizId}/${q.id}`, { quizId: v.quizId, quizTitle: v.quiz.title, questionId: q.id });
    }
  }
  return [...uses.values()];
}

/** Removes everything a volume left: its entry first (so it is no longer listed), its files, builds and upload. */
export async function removeVolumeFiles(service: CourseVolumeService, id: string): Promise<void> {
  await service.storage.delete(catalogueKey(id));
  for (const o of await service.storage.list(volumePrefix(id))) await service.storage.delete(o.key);
  await rm(resolve(service.paths.cache, id), { recursive: true, force: true });
  await rm(join(service.uploadsDir, id), { force: true });
  await rm(join(service.uploadsDir, `${id}.json`), { force: true });
  await rm(join(service.stagingDir, id), { recursive: true, force: true });
}

export async function deleteCourseVolume(db: Db, service: CourseVolumeService, courseId: string, id: string) {
  const row = await db.courseVolume.findFirst({ where: { id, courseId } });
  if (!row) throw notFound("This course has no such volume (it may have been deleted already).");
  const uses = await volumeUses(db, courseId, id);
  if (uses.length)
    throw conflict(
      `"${row.title}" is used by ${uses.length === 1 ? "a published question" : `${uses.length} published questions`}: ${uses.map((u) => `${u.quizTitle} (${u.questionId})`).join(", ")}. Students' attempts and the grader need it; move those questions to another data set first.`,
      "volume_in_use",
      { uses },
    );
  await db.courseVolume.delete({ where: { id } });
  await removeVolumeFiles(service, id);
}
