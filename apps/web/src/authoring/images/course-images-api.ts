// The course's images for question texts (apps/api/src/routes/course-images.ts). Replies are parsed with the
// shared schemas (quiz-schema api/authoring.ts). The upload goes through XMLHttpRequest because fetch cannot report
// upload progress; the body is the file itself, and the server judges its type by its bytes.
import {
  COURSE_IMAGE_MAX_BYTES,
  CourseImageListSchema,
  CourseImageSchema,
  type CourseImage,
  type CourseImageList,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import { callJson } from "../../lib/http/call-json.ts";
import { HttpError } from "../../lib/http/http-error.ts";

const base = "/api/authoring/images";

export const listCourseImages = (signal?: AbortSignal): Promise<CourseImageList> =>
  callJson(CourseImageListSchema, "GET", base, undefined, signal);

export async function deleteCourseImage(id: string): Promise<void> {
  await callJson(z.null(), "DELETE", `${base}/${encodeURIComponent(id)}`);
}

/** "2.4 MB", as the server words sizes in its messages. */
export function formatBytes(n: number): string {
  if (n < 1024) return `${n} bytes`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  return `${(n / 1024 / 1024).toFixed(1)} MB`;
}

/** Uploads one file; `onProgress` gets the fraction sent (0..1). Refusals are HttpErrors with the server's words. */
export function uploadCourseImage(file: File, onProgress: (fraction: number) => void): Promise<CourseImage> {
  // The server refuses it too, but only after the browser has sent it all: say so before sending megabytes.
  if (file.size > COURSE_IMAGE_MAX_BYTES)
    return Promise.reject(
      new HttpError(
        413,
        `An image may be at most ${formatBytes(COURSE_IMAGE_MAX_BYTES)}; this file is ${formatBytes(file.size)}. Make it smaller (fewer pixels, or JPEG/WebP) and upload it again.`,
        "image_too_large",
      ),
    );
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open("POST", `${base}?name=${encodeURIComponent(file.name || "pasted image")}`);
    xhr.withCredentials = true;
    xhr.setRequestHeader("content-type", file.type || "application/octet-stream");
    xhr.upload.onprogress = (e) => {
      if (e.lengthComputable) onProgress(e.loaded / e.total);
    };
    xhr.onerror = () =>
      reject(new HttpError(0, "The upload did not reach the server; check your connection and try again.", "network"));
    xhr.onload = () => {
      let body: unknown;
      try {
        body = JSON.parse(xhr.responseText);
      } catch {
        body = null;
      }
      if (xhr.status >= 200 && xhr.status < 300) {
        const parsed = CourseImageSchema.safeParse(body);
        if (parsed.success) resolve(parsed.data);
        else reject(new HttpError(xhr.status, "The server's reply could not be read; reload the page.", "bad_reply"));
        return;
      }
      const error = (body as { error?: { code?: string; message?: string } } | null)?.error;
      reject(new HttpError(xhr.status, error?.message ?? `The server answered ${xhr.status}.`, error?.code));
    };
    xhr.send(file);
  });
}
