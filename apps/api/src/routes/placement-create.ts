// Placing a quiz in the session's course from the web app (quiz/place-quiz.ts): the quizzes it may place, and a
// new placement. Instructors only; the course is always the session's.
import { NewPlacementSchema, PlaceableQuizListSchema, PlacementSchema } from "@volumevisual/quiz-schema";
import { Router } from "express";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";
import { placeableQuizzes, placeQuiz } from "../quiz/place-quiz.ts";
import { placementView } from "../quiz/placements.ts";

for (const [schema, id] of [
  [PlaceableQuizListSchema, "PlaceableQuizList"],
  [NewPlacementSchema, "NewPlacement"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function placementCreateRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();
  defineRoute(ctx, router, {
    method: "get",
    path: "/placeable-quizzes",
    tag: "placements",
    summary: "The quizzes an instructor may place in this course: every shipped one and the course's published ones",
    access: ["instructor"],
    responses: { 200: PlaceableQuizListSchema },
    handler: async ({ auth }) => ({
      status: 200 as const,
      body: { quizzes: await placeableQuizzes(db(), auth.courseId) },
    }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements",
    tag: "placements",
    summary: "Place a quiz in this course, without an LMS (its students then see it and can take it)",
    description:
      "404 when no quiz the course may place has this id (another course's quiz included), 409 `quiz_unpublished` " +
      "for a course quiz never published, 422 `due_date_past` for a due date already past.",
    access: ["instructor"],
    body: NewPlacementSchema,
    responses: { 201: PlacementSchema },
    errors: [404, 409, 422],
    handler: async ({ auth, body }) => {
      const row = await placeQuiz(db(), ctx.config, auth, body);
      return { status: 201 as const, body: await placementView(db(), auth, row) };
    },
  });
  return router;
}
