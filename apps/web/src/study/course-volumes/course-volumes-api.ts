// The course's shared volumes from the web app: the list with its quota and delete through callJson (parsed with
// the shared schemas), and the resumable upload through tus-js-client against /api/course-volumes/uploads
// (apps/api/src/course-volumes/uploads.ts). tus-js-client keeps where each file's upload is in localStorage, so
// a share that stopped (a closed tab, a dropped connection, Pause) goes on from there with the same file.
import {
  CourseVolumeAcceptedSchema,
  CourseVolumeListSchema,
  type CourseVolume,
  type CourseVolumeList,
} from "@volumevisual/quiz-schema";
import { Upload } from "tus-js-client";
import { z } from "zod";
import { callJson } from "../../lib/http/call-json.ts";

export const UPLOAD_ENDPOINT = "/api/course-volumes/uploads";

export const listCourseVolumes = (signal?: AbortSignal): Promise<CourseVolumeList> =>
  callJson(CourseVolumeListSchema, "GET", "/api/course-volumes", undefined, signal);

export const deleteCourseVolume = (id: string): Promise<null> =>
  callJson(z.null(), "DELETE", `/api/course-volumes/${encodeURIComponent(id)}`);

export interface ShareRequest {
  file: File;
  title: string;
  description: string;
  onProgress: (sent: number, total: number) => void;
  /** A stopped upload of this file was found and goes on from where it was. */
  onResume?: () => void;
}

export interface Share {
  /** Resolves with the accepted volume, or rejects with the server's message (the importer's, the quota's). */
  done: Promise<CourseVolume>;
  /** Stops sending; `resume` goes on from the last byte the server has. */
  pause(): void;
  resume(): void;
  /** Stops and asks the server to drop what it has. */
  cancel(): Promise<void>;
}

/** The API's error sentence from a tus reply, or a sentence of our own for a connection that failed. */
function messageOf(err: unknown): string {
  const res = (err as { originalResponse?: { getBody(): string; getStatus(): number } | null }).originalResponse;
  if (res) {
    try {
      const body = JSON.parse(res.getBody()) as { error?: { message?: string } };
      if (body.error?.message) return body.error.message;
    } catch {
      // not the API's JSON: say what the status means below
    }
    return `The server answered ${res.getStatus()}.`;
  }
  return "The connection to the server failed. Check the network and choose Resume: the upload goes on where it stopped.";
}

export function shareVolume(req: ShareRequest): Share {
  let settle: { resolve: (v: CourseVolume) => void; reject: (e: Error) => void };
  const done = new Promise<CourseVolume>((resolve, reject) => (settle = { resolve, reject }));
  const upload = new Upload(req.file, {
    endpoint: UPLOAD_ENDPOINT,
    metadata: { filename: req.file.name, title: req.title, description: req.description },
    chunkSize: 8 * 1024 * 1024,
    retryDelays: [0, 1000, 3000, 5000],
    removeFingerprintOnSuccess: true,
    onProgress: req.onProgress,
    onShouldRetry: (err) => {
      const status = (err as { originalResponse?: { getStatus(): number } | null }).originalResponse?.getStatus();
      // The quota, a refused file or a missing session will not change by trying again.
      return status === undefined || status >= 500 || status === 409 || status === 423;
    },
    onError: (err) => settle.reject(new Error(messageOf(err))),
    onSuccess: ({ lastResponse }) => {
      try {
        settle.resolve(CourseVolumeAcceptedSchema.parse(JSON.parse(lastResponse.getBody())).volume);
      } catch {
        settle.reject(new Error("The server accepted the file but its reply could not be read; reload the page."));
      }
    },
  });
  void upload.findPreviousUploads().then((previous) => {
    const last = previous[0];
    if (last) {
      upload.resumeFromPreviousUpload(last);
      req.onResume?.();
    }
    upload.start();
  });
  return {
    done,
    pause: () => void upload.abort(false),
    resume: () => upload.start(),
    cancel: async () => {
      await upload.abort(true).catch(() => undefined);
      settle.reject(new Error("Cancelled: nothing of this file was kept."));
    },
  };
}
