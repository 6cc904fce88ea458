// The resumable upload of a volume to share (the tus protocol, through @tus/server and its file store), mounted
// in Express under /api/course-volumes/uploads. It is not declared with defineRoute because tus is a protocol of
// its own over one URL and four methods (POST creates, HEAD says how much arrived, PATCH appends, DELETE
// abandons), with its own headers and bodies that the library reads and writes; the gate below does for every tus
// request what defineRoute does for a route (session, cross-site check, role), and also keeps each upload to the
// course that began it. routes/authz.int.test.ts covers these URLs for every kind of caller.
import { AsyncLocalStorage } from "node:async_hooks";
import { mkdirSync } from "node:fs";
import { rm } from "node:fs/promises";
import { join } from "node:path";
import { FileStore } from "@tus/file-store";
import { Server } from "@tus/server";
import {
  CourseVolumeAcceptedSchema,
  CourseVolumeUploadMetadataSchema,
  datasetVariable,
} from "@volumevisual/quiz-schema";
import type { RequestHandler, Router } from "express";
import { bearerToken, cookieSessionToken, sessionToken } from "../auth/cookies.ts";
import { findSession, type Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { assertSameSite } from "../http/api-route.ts";
import { describeZodError, forbidden, HttpError, notFound, unauthorized } from "../http/errors.ts";
import { acceptUpload, VolumeRefusedError } from "./accept.ts";
import type { CourseVolumeService } from "./service.ts";
import { newCourseVolumeId, removeVolumeFiles, reserveUpload, toCourseVolume } from "./volumes.ts";

export const UPLOADS_PATH = "/course-volumes/uploads";

/** tus answers a thrown error with its `status_code` and `body`; the body is the API's usual error JSON. */
class TusReplyError extends Error {
  override name = "TusReplyError";
  readonly body: string;
  constructor(
    readonly status_code: number,
    code: string,
    message: string,
  ) {
    super(message);
    this.body = JSON.stringify({ error: { code, message } });
  }
}
const tusError = (status: number, code: string, message: string) => new TusReplyError(status, code, message);

/**
 * tus's FileStore, less the folder check its constructor starts: that check makes the folder asynchronously and
 * throws from a callback when it fails, an uncaught exception that ends the process (a server whose DATA_DIR is
 * removed while it starts or stops). mountVolumeUploads makes the folder first, synchronously, where a failure is
 * an ordinary error.
 */
export class UploadFileStore extends FileStore {}
(UploadFileStore.prototype as unknown as { checkOrCreateDirectory: () => void }).checkOrCreateDirectory = () => {};

export function mountVolumeUploads(ctx: AppContext, router: Router, service: CourseVolumeService): void {
  const caller = new AsyncLocalStorage<Auth>();
  const db = () => ctx.db();
  mkdirSync(service.uploadsDir, { recursive: true });
  const tus = new Server({
    path: `/api${UPLOADS_PATH}`,
    datastore: new UploadFileStore({ directory: service.uploadsDir }),
    relativeLocation: true,
    // Same-origin only: the web app is served from this origin, and no other site may drive an upload.
    allowedOrigins: () => false,
    maxSize: service.quotaBytes,
    namingFunction: () => newCourseVolumeId(),
    async onUploadCreate(_req, upload) {
      const auth = caller.getStore() as Auth;
      if (upload.size === undefined || upload.sizeIsDeferred)
        throw tusError(400, "length_required", "Say the file's length when the upload starts (Upload-Length).");
      // tus sends an empty value as a key alone, which the library reads as null: an empty description is "".
      const fields = Object.entries(upload.metadata ?? {}).map(([k, v]) => [k, v ?? ""]);
      const meta = CourseVolumeUploadMetadataSchema.safeParse(Object.fromEntries(fields));
      if (!meta.success) throw tusError(400, "invalid_request", describeZodError(meta.error, "metadata"));
      try {
        await reserveUpload(db(), service, {
          id: upload.id,
          courseId: auth.courseId,
          userId: auth.userId,
          fileName: meta.data.filename,
          title: meta.data.title,
          description: meta.data.description,
          bytes: upload.size,
        });
      } catch (err) {
        if (err instanceof HttpError) throw tusError(err.status, err.code, err.message);
        throw err;
      }
      return {};
    },
    async onUploadFinish(_req, upload) {
      const row = await db().courseVolume.findUnique({ where: { id: upload.id } });
      if (!row) throw tusError(404, "not_found", "This upload was cleaned up before it finished; start it again.");
      let entry;
      try {
        entry = await acceptUpload(service, {
          id: row.id,
          uploadPath: join(service.uploadsDir, row.id),
          fileName: row.fileName,
          title: row.title,
          description: row.description,
        });
      } catch (err) {
        await db().courseVolume.deleteMany({ where: { id: row.id } });
        await removeVolumeFiles(service, row.id);
        if (err instanceof VolumeRefusedError)
          throw tusError(
            422,
            "volume_refused",
            `${row.fileName} was not shared: ${err.message}. Nothing of it was kept; fix the file and share it again.`,
          );
        ctx.log.error({ err, volume: row.id }, "course volumes: accepting an upload failed");
        throw tusError(500, "internal", "The volume could not be stored; try sharing it again.");
      }
      await rm(join(service.uploadsDir, `${row.id}.json`), { force: true });
      const variable = datasetVariable(entry) ?? entry.variables[0]!;
      const ready = await db().courseVolume.update({
        where: { id: row.id },
        data: {
          state: "ready",
          dims: [...entry.dims],
          voxelType: variable.type,
          storedBytes: BigInt(variable.fileBytes),
          readyAt: new Date(),
        },
      });
      // Start the meshes and the similarity map now, so the first student to open it waits less.
      service
        .coordinator()
        .ensure({ entry, variable })
        .catch((err: unknown) => ctx.log.warn({ err, volume: row.id }, "course volumes: the build failed"));
      return {
        status_code: 200,
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(CourseVolumeAcceptedSchema.parse({ volume: toCourseVolume(ready) })),
      };
    },
  });

  const gate: RequestHandler = async (req, res, next) => {
    try {
      const token = sessionToken(req);
      const auth = token ? await findSession(db(), token) : null;
      const bearerOnly = bearerToken(req) !== null && cookieSessionToken(req) === null;
      if (!["GET", "HEAD", "OPTIONS"].includes(req.method) && !bearerOnly) assertSameSite(req, ctx.config.PUBLIC_URL);
      if (!auth) throw unauthorized("Sign in first (your session may have expired).");
      if (auth.role !== "instructor") throw forbidden("Only the course's instructors may share volumes to it.");
      const id = req.params["uploadId"];
      // tus's GET would send the unfinished bytes back: nobody needs them.
      if (req.method === "GET") throw notFound("Unfinished uploads are not served.");
      if (typeof id === "string") {
        const row = await db().courseVolume.findFirst({ where: { id, courseId: auth.courseId, state: "uploading" } });
        if (!row)
          throw notFound(
            "This course has no unfinished upload by that name: it may have finished, been cancelled, or been cleaned up after a day. Share the file again.",
          );
      }
      req.url = req.originalUrl;
      // An abandoned upload gives its share of the quota back before the reply goes (tus replies before it returns,
      // so a listing right after the reply would still count it); its files go after, or with the sweep of files
      // no row names.
      const abandoned = req.method === "DELETE" && typeof id === "string" ? id : null;
      if (abandoned) await db().courseVolume.deleteMany({ where: { id: abandoned, state: "uploading" } });
      await caller.run(auth, () => tus.handle(req, res));
      if (abandoned) await removeVolumeFiles(service, abandoned);
    } catch (err) {
      next(err);
    }
  };
  router.all(UPLOADS_PATH, gate);
  router.all(`${UPLOADS_PATH}/:uploadId`, gate);
}
