// A course's images for question texts (apps/api/src/authoring/images/):
//   POST   /api/authoring/images?name=<file name>   the image's bytes as the body (instructors)
//   GET    /api/authoring/images                    the course's images and its quota (instructors)
//   DELETE /api/authoring/images/:id                (instructors)
//   GET    /api/course-images/:courseId/:file       the bytes, for any signed-in member of THAT course
// The upload is a raw body, not JSON: the browser sends the File as it is. Its type is judged by its bytes; the
// served reply carries the stored type, nosniff and a CSP that lets nothing in it run.
import { resolve } from "node:path";
import {
  COURSE_IMAGE_MAX_BYTES,
  CourseImageListSchema,
  CourseImageSchema,
  storableText,
} from "@volumevisual/quiz-schema";
import express, { Router, type RequestHandler } from "express";
import { z } from "zod";
import {
  deleteCourseImage,
  listCourseImages,
  readCourseImage,
  tooLarge,
  uploadCourseImage,
} from "../authoring/images/course-images.ts";
import { diskImageStorage, type CourseImageStorage } from "../authoring/images/image-storage.ts";
import type { AppContext } from "../context.ts";
import { repoRoot } from "../db/migrations.ts";
import { defineRoute } from "../http/api-route.ts";
import { badRequest, notFound } from "../http/errors.ts";
import { named } from "../http/openapi.ts";

const INSTRUCTOR = ["instructor"] as const;
const ALL = ["student", "ta", "instructor"] as const;

for (const [schema, id] of [
  [CourseImageSchema, "CourseImage"],
  [CourseImageListSchema, "CourseImageList"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

const UploadQuery = z.object({
  name: storableText(z.string().trim().min(1, "name the file").max(200, "at most 200 characters")),
});

export function courseImageDir(ctx: AppContext): string {
  return resolve(repoRoot, ctx.config.DATA_DIR, "course-images");
}

/**
 * The body as bytes, whatever Content-Type the browser gave it (the bytes decide). A declared length over the
 * limit is refused before reading; a body that turns out longer stops at the limit.
 */
function rawImageBody(): RequestHandler {
  const raw = express.raw({ type: () => true, limit: COURSE_IMAGE_MAX_BYTES });
  return (req, res, next) => {
    const declared = Number(req.get("content-length"));
    if (Number.isFinite(declared) && declared > COURSE_IMAGE_MAX_BYTES) {
      next(tooLarge(declared));
      return;
    }
    raw(req, res, (err?: unknown) => {
      if (err && (err as { type?: unknown }).type === "entity.too.large") next(tooLarge(null));
      else next(err);
    });
  };
}

export function courseImageRoutes(ctx: AppContext, given?: CourseImageStorage): Router {
  const router = Router();
  const db = () => ctx.db();
  const storage = given ?? diskImageStorage(courseImageDir(ctx));

  router.post("/authoring/images", rawImageBody());
  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/images",
    tag: "authoring",
    summary: "Upload an image for question texts (PNG, JPEG, WebP or GIF; the bytes as the body)",
    description:
      "The body is the file itself (any Content-Type; its type is judged by its bytes). At most 5 MB a file and " +
      "100 MB a course; SVG is refused. The same bytes again return the image already stored (200).",
    access: INSTRUCTOR,
    query: UploadQuery,
    responses: { 200: CourseImageSchema, 201: CourseImageSchema },
    errors: [400, 413, 415],
    handler: async ({ req, auth, query }) => {
      if (!Buffer.isBuffer(req.body)) throw badRequest("Send the image's bytes as the request body.", "no_image");
      const { image, created } = await uploadCourseImage(db(), storage, {
        courseId: auth.courseId,
        userId: auth.userId,
        originalName: query.name,
        bytes: req.body,
      });
      return created ? { status: 201 as const, body: image } : { status: 200 as const, body: image };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/authoring/images",
    tag: "authoring",
    summary: "The course's images for question texts, newest first, and how much of its quota they use",
    access: INSTRUCTOR,
    responses: { 200: CourseImageListSchema },
    handler: async ({ auth }) => ({ status: 200 as const, body: await listCourseImages(db(), auth.courseId) }),
  });

  defineRoute(ctx, router, {
    method: "delete",
    path: "/authoring/images/:id",
    tag: "authoring",
    summary: "Delete an image of the course (question texts that link it show its alt text instead)",
    access: INSTRUCTOR,
    params: z.object({ id: z.uuid() }),
    responses: { 204: null },
    errors: [404],
    handler: async ({ auth, params }) => {
      await deleteCourseImage(db(), storage, auth.courseId, params.id);
      return { status: 204 as const, body: undefined };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/course-images/:courseId/:file",
    tag: "authoring",
    summary: "An image of a course, for members of that course only",
    access: ALL,
    params: z.object({ courseId: z.uuid(), file: z.string().max(80) }),
    responses: { 200: { binary: "image/*" } },
    errors: [404],
    etag: true,
    handler: async ({ req, res, auth, params }) => {
      // Another course's image is "not found", not "forbidden": its existence is not told either.
      const found =
        params.courseId === auth.courseId ? await readCourseImage(db(), storage, params.courseId, params.file) : null;
      if (!found) throw notFound("This course has no such image (it may have been deleted).");
      const etag = `"${found.sha256.slice(0, 32)}"`;
      res.setHeader("ETag", etag);
      // The bytes behind a URL never change (the URL names their hash); private: members of the course only.
      res.setHeader("Cache-Control", "private, max-age=86400");
      res.setHeader("X-Content-Type-Options", "nosniff");
      res.setHeader("Content-Security-Policy", "default-src 'none'; frame-ancestors 'none'; sandbox");
      if (req.get("if-none-match") === etag) {
        res.status(304).end();
        return { status: 200 as const, body: undefined };
      }
      res.status(200).type(found.contentType).send(found.bytes);
      return { status: 200 as const, body: undefined };
    },
  });
  return router;
}
