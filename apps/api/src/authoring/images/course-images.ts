// A course's images for question texts: upload (judged by its bytes, within the per-file limit and the course's
// quota), list and delete. The same bytes uploaded twice are one row and one file (the sha256 names both), and a
// course's uploads take turns on an advisory lock so two at once cannot both squeeze under the quota.
import { createHash } from "node:crypto";
import { COURSE_IMAGE_MAX_BYTES, type CourseImage, type CourseImageList } from "@volumevisual/quiz-schema";
import type { Db } from "../../db/client.ts";
import { badRequest, HttpError, notFound } from "../../http/errors.ts";
import type { CourseImageStorage } from "./image-storage.ts";
import { inspectImage } from "./inspect-image.ts";

export const COURSE_IMAGE_QUOTA_BYTES = 100 * 1024 * 1024;

const EXT: Record<string, string> = {
  "image/png": "png",
  "image/jpeg": "jpg",
  "image/webp": "webp",
  "image/gif": "gif",
};

interface Row {
  id: string;
  courseId: string;
  sha256: string;
  originalName: string;
  contentType: string;
  bytes: number;
  width: number;
  height: number;
  createdAt: Date;
}

/** `<sha256>.<ext>`: the image's name on disk and in its URL. */
export const imageFileName = (row: Pick<Row, "sha256" | "contentType">) => `${row.sha256}.${EXT[row.contentType]}`;

/** Where question texts link the image; routes/course-images.ts serves it to members of the course. */
export const courseImageUrl = (row: Pick<Row, "courseId" | "sha256" | "contentType">) =>
  `/api/course-images/${row.courseId}/${imageFileName(row)}`;

export const toCourseImage = (row: Row): CourseImage => ({
  id: row.id,
  url: courseImageUrl(row),
  originalName: row.originalName,
  contentType: row.contentType as CourseImage["contentType"],
  bytes: row.bytes,
  width: row.width,
  height: row.height,
  createdAt: row.createdAt.toISOString(),
});

/** "2.4 MB": sizes in the messages people read. */
export function formatBytes(n: number): string {
  if (n < 1024) return `${n} bytes`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  return `${(n / 1024 / 1024).toFixed(1)} MB`;
}

export function tooLarge(bytes: number | null): HttpError {
  const size = bytes === null ? "larger than that" : formatBytes(bytes);
  return new HttpError(
    413,
    "image_too_large",
    `An image may be at most ${formatBytes(COURSE_IMAGE_MAX_BYTES)}; this file is ${size}. Make it smaller (fewer pixels, or JPEG/WebP) and upload it again.`,
  );
}

export interface Upload {
  courseId: string;
  userId: string;
  originalName: string;
  bytes: Buffer;
}

/** Stores the image, or finds the row of the same bytes; `created` says which. */
export async function uploadCourseImage(
  db: Db,
  storage: CourseImageStorage,
  upload: Upload,
): Promise<{ image: CourseImage; created: boolean }> {
  if (upload.bytes.length === 0) throw badRequest("The file is empty.", "empty_image");
  if (upload.bytes.length > COURSE_IMAGE_MAX_BYTES) throw tooLarge(upload.bytes.length);
  const inspected = inspectImage(upload.bytes);
  if ("refused" in inspected) throw new HttpError(415, "unsupported_image", inspected.refused);
  const sha256 = createHash("sha256").update(upload.bytes).digest("hex");
  const outcome = await db.$transaction(async (tx) => {
    await tx.$queryRaw`SELECT 1 AS locked FROM pg_advisory_xact_lock(hashtextextended(${`volumevisual:course-images:${upload.courseId}`}, 7))`;
    const existing = await tx.courseImage.findUnique({
      where: { courseId_sha256: { courseId: upload.courseId, sha256 } },
    });
    if (existing) return { row: existing, created: false };
    const used = (await tx.courseImage.aggregate({ where: { courseId: upload.courseId }, _sum: { bytes: true } }))._sum
      .bytes;
    const usedBytes = used ?? 0;
    if (usedBytes + upload.bytes.length > COURSE_IMAGE_QUOTA_BYTES)
      throw new HttpError(
        413,
        "image_quota_exceeded",
        `This course's images use ${formatBytes(usedBytes)} of ${formatBytes(COURSE_IMAGE_QUOTA_BYTES)}; this file (${formatBytes(upload.bytes.length)}) does not fit. Delete images the quizzes no longer use, then upload it again.`,
      );
    const row = await tx.courseImage.create({
      data: {
        courseId: upload.courseId,
        sha256,
        originalName: upload.originalName,
        contentType: inspected.contentType,
        bytes: upload.bytes.length,
        width: inspected.width,
        height: inspected.height,
        uploadedById: upload.userId,
      },
    });
    return { row, created: true };
  });
  if (outcome.created) {
    try {
      await storage.put(upload.courseId, imageFileName(outcome.row), upload.bytes);
    } catch (err) {
      // No row without its file: the upload failed as a whole and may be tried again.
      await db.courseImage.delete({ where: { id: outcome.row.id } });
      throw err;
    }
  }
  return { image: toCourseImage(outcome.row), created: outcome.created };
}

export async function listCourseImages(db: Db, courseId: string): Promise<CourseImageList> {
  const rows = await db.courseImage.findMany({ where: { courseId }, orderBy: [{ createdAt: "desc" }, { id: "asc" }] });
  return {
    images: rows.map(toCourseImage),
    usedBytes: rows.reduce((sum, r) => sum + r.bytes, 0),
    quotaBytes: COURSE_IMAGE_QUOTA_BYTES,
  };
}

/** Deletes the image of this course (404 for another course's), its row first so no URL serves it meanwhile. */
export async function deleteCourseImage(
  db: Db,
  storage: CourseImageStorage,
  courseId: string,
  id: string,
): Promise<void> {
  const row = await db.courseImage.findFirst({ where: { id, courseId } });
  if (!row) throw notFound("This course has no such image (it may have been deleted already).");
  await db.courseImage.delete({ where: { id: row.id } });
  await storage.remove(courseId, imageFileName(row));
}

/** The bytes and type of `<sha256>.<ext>` of the course, or null when there is none. */
export async function readCourseImage(
  db: Db,
  storage: CourseImageStorage,
  courseId: string,
  file: string,
): Promise<{ bytes: Buffer; contentType: string; sha256: string } | null> {
  const match = /^([0-9a-f]{64})\.(png|jpg|webp|gif)$/.exec(file);
  if (!match) return null;
  const row = await db.courseImage.findUnique({ where: { courseId_sha256: { courseId, sha256: match[1]! } } });
  if (!row || imageFileName(row) !== file) return null;
  const bytes = await storage.get(courseId, file);
  return bytes ? { bytes, contentType: row.contentType, sha256: row.sha256 } : null;
}
