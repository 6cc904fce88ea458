// Volumes an instructor shares to the course (apps/api/src/course-volumes/):
//   POST/HEAD/PATCH/DELETE /api/course-volumes/uploads[/:id]   the resumable upload (tus; course-volumes/uploads.ts)
//   GET    /api/course-volumes                               the course's volumes and its quota (instructors)
//   DELETE /api/course-volumes/:id                           refused (409) while a published question uses it
// Once accepted, a volume is a data set of the course: GET /api/datasets lists it for the course's members and the
// data set routes serve its files to them alone (routes/datasets.ts).
import { CourseVolumeIdSchema, CourseVolumeListSchema, CourseVolumeSchema } from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { courseVolumeService, type CourseVolumeService } from "../course-volumes/service.ts";
import { startUploadSweeper } from "../course-volumes/sweep.ts";
import { mountVolumeUploads } from "../course-volumes/uploads.ts";
import { deleteCourseVolume, listCourseVolumes } from "../course-volumes/volumes.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";

const INSTRUCTOR = ["instructor"] as const;

for (const [schema, id] of [
  [CourseVolumeSchema, "CourseVolume"],
  [CourseVolumeListSchema, "CourseVolumeList"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function courseVolumeRoutes(ctx: AppContext, service: CourseVolumeService = courseVolumeService(ctx)): Router {
  const router = Router();
  const db = () => ctx.db();
  mountVolumeUploads(ctx, router, service);
  const stop = startUploadSweeper(db, service, ctx.log);
  ctx.onClose(stop);

  defineRoute(ctx, router, {
    method: "get",
    path: "/course-volumes",
    tag: "course volumes",
    summary: "The volumes shared to the course (unfinished uploads too), newest first, and the course's quota",
    access: INSTRUCTOR,
    responses: { 200: CourseVolumeListSchema },
    handler: async ({ auth }) => ({
      status: 200 as const,
      body: await listCourseVolumes(db(), service, auth.courseId),
    }),
  });

  defineRoute(ctx, router, {
    method: "delete",
    path: "/course-volumes/:id",
    tag: "course volumes",
    summary: "Delete a shared volume (or an unfinished upload) and everything built from it",
    description:
      "Refused with 409 `volume_in_use`, naming the questions in `error.details.uses`, while a published question of the course uses the volume.",
    access: INSTRUCTOR,
    params: z.object({ id: CourseVolumeIdSchema }),
    responses: { 204: null },
    errors: [404, 409],
    handler: async ({ auth, params }) => {
      await deleteCourseVolume(db(), service, auth.courseId, params.id);
      return { status: 204 as const, body: undefined };
    },
  });
  return router;
}
