// Images that copied questions link from another course (`/api/course-images/<course>/<sha256>.<ext>`): each is
// uploaded into the session's course (within its quota, like any upload) and its links are rewritten, so that the
// copy shows its images to this course's members, whom the other course's URL refuses.
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import { readCourseImage, uploadCourseImage } from "../images/course-images.ts";
import type { CourseImageStorage } from "../images/image-storage.ts";

const LINK = /\/api\/course-images\/([0-9a-f-]{36})\/([0-9a-f]{64}\.(?:png|jpg|webp|gif))/g;

function strings(value: unknown, visit: (s: string) => void): void {
  if (typeof value === "string") visit(value);
  else if (Array.isArray(value)) value.forEach((v) => strings(v, visit));
  else if (value && typeof value === "object") Object.values(value).forEach((v) => strings(v, visit));
}

function rewrite<T>(value: T, map: (s: string) => string): T {
  if (typeof value === "string") return map(value) as T;
  if (Array.isArray(value)) return value.map((v: unknown) => rewrite(v, map)) as T;
  if (value && typeof value === "object")
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, rewrite(v, map)])) as T;
  return value;
}

/** The questions with the source course's images copied into `auth.courseId` and linked there. */
export async function copyLinkedImages<T>(
  db: Db,
  storage: CourseImageStorage,
  auth: Pick<Auth, "courseId" | "userId">,
  sourceCourseId: string,
  questions: T[],
): Promise<T[]> {
  const files = new Set<string>();
  strings(questions, (s) => {
    for (const m of s.matchAll(LINK)) if (m[1] === sourceCourseId) files.add(m[2]!);
  });
  const moved = new Map<string, string>();
  for (const file of files) {
    const image = await readCourseImage(db, storage, sourceCourseId, file);
    // A link to an image that is gone stays as it was: it shows nothing either way.
    if (!image) continue;
    const row = await db.courseImage.findUnique({
      where: { courseId_sha256: { courseId: sourceCourseId, sha256: image.sha256 } },
      select: { originalName: true },
    });
    const { image: copy } = await uploadCourseImage(db, storage, {
      courseId: auth.courseId,
      userId: auth.userId,
      originalName: row?.originalName ?? file,
      bytes: image.bytes,
    });
    moved.set(`/api/course-images/${sourceCourseId}/${file}`, copy.url);
  }
  if (moved.size === 0) return questions;
  return rewrite(questions, (s) => s.replace(LINK, (link) => moved.get(link) ?? link));
}
