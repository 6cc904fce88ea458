// The quizzes staff may place: the shipped ones (from quizzes/*.yaml) and the session course's own published ones
// (apps/api/src/authoring/), for instructors choosing what to place (LTI deep linking, lti/deep-linking.ts).
import { Router } from "express";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { QuizListSchema } from "./api-schemas.ts";

export function quizRoutes(ctx: AppContext): Router {
  const router = Router();
  defineRoute(ctx, router, {
    method: "get",
    path: "/quizzes",
    tag: "placements",
    summary: "The installed quizzes",
    access: ["ta", "instructor"],
    responses: { 200: QuizListSchema },
    handler: async ({ auth }) => {
      const db = ctx.db();
      const rows = await db.quiz.findMany({
        where: { OR: [{ courseId: null }, { courseId: auth.courseId, currentHash: { not: "" } }] },
        orderBy: { id: "asc" },
        select: { id: true, title: true, archivedAt: true },
      });
      const quizzes = [];
      for (const r of rows) {
        const v = await quizVersion(db, await currentQuizVersionId(db, r.id));
        quizzes.push({
          id: r.id,
          title: r.title,
          questionCount: v.quiz.questions.length,
          maxScore: v.maxScore,
          archived: r.archivedAt !== null,
        });
      }
      return { status: 200 as const, body: { quizzes } };
    },
  });
  return router;
}
