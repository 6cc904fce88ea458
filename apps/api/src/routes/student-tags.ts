// Staff tags of the course's students (apps/api/src/analytics/tags.ts), for the statistics page's tag editor and its
// `tags` grouping. The placement in the path only names the course (a placement of the session's course); tags are
// the course's. TAs and instructors read and set them; students never reach these routes.
import { StudentTagInputSchema, StudentTagsSchema } from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import { listStudentTags, setStudentTags } from "../analytics/tags.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";
import { placementFor } from "../quiz/access.ts";

const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });
const PlacementUser = z.object({ placementId: z.uuid(), userId: z.uuid() });
const StudentTagRowSchema = StudentTagsSchema.shape.students.element;

for (const [schema, id] of [
  [StudentTagsSchema, "StudentTags"],
  [StudentTagRowSchema, "StudentTagRow"],
  [StudentTagInputSchema, "StudentTagInput"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function studentTagRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/student-tags",
    tag: "statistics",
    summary: "The course's students with the tags staff gave them",
    access: STAFF,
    params: Placement,
    responses: { 200: StudentTagsSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await listStudentTags(db(), p.courseId) };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/placements/:placementId/student-tags/:userId",
    tag: "statistics",
    summary: "Replace a student's tags (course-wide)",
    description: "Tags are trimmed, 1-40 characters, at most 20; a repeated tag is kept once. `[]` removes them all.",
    access: STAFF,
    params: PlacementUser,
    body: StudentTagInputSchema,
    responses: { 200: StudentTagRowSchema },
    errors: [400, 404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await setStudentTags(db(), p.courseId, params.userId, body) };
    },
  });
  return router;
}
