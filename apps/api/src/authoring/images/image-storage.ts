// Where the bytes of course images live, behind an interface small enough for an object store to implement later:
// one file per course and content hash, DATA_DIR/course-images/<courseId>/<sha256>.<ext>. Writes go to a temporary
// file renamed into place, so a crash never leaves half an image and two API processes writing the same bytes agree.
import { randomUUID } from "node:crypto";
import { mkdir, readFile, rename, rm, writeFile } from "node:fs/promises";
import { join } from "node:path";

export interface CourseImageStorage {
  put(courseId: string, file: string, bytes: Buffer): Promise<void>;
  /** The bytes, or null when there is no such file. */
  get(courseId: string, file: string): Promise<Buffer | null>;
  /** Removes the file; nothing happens when it is already gone. */
  remove(courseId: string, file: string): Promise<void>;
}

/** `file` is always `<sha256>.<ext>`, made by course-images.ts, never a name a client sent. */
const SAFE_FILE = /^[0-9a-f]{64}\.(png|jpg|webp|gif)$/;
const SAFE_ID = /^[0-9a-f-]{36}$/;

export function diskImageStorage(dir: string): CourseImageStorage {
  const pathOf = (courseId: string, file: string) => {
    if (!SAFE_ID.test(courseId) || !SAFE_FILE.test(file)) throw new Error(`not a course image name: ${file}`);
    return join(dir, courseId, file);
  };
  return {
    async put(courseId, file, bytes) {
      const path = pathOf(courseId, file);
      await mkdir(join(dir, courseId), { recursive: true });
      const temporary = `${path}.${randomUUID()}.tmp`;
      await writeFile(temporary, bytes);
      await rename(temporary, path);
    },
    async get(courseId, file) {
      try {
        return await readFile(pathOf(courseId, file));
      } catch (err) {
        if ((err as NodeJS.ErrnoException).code === "ENOENT") return null;
        throw err;
      }
    },
    async remove(courseId, file) {
      await rm(pathOf(courseId, file), { force: true });
    },
  };
}
