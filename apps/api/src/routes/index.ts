// Every API router, mounted under /api. Each feature adds its router here, one line each.
import { Router } from "express";
import type { AppContext } from "../context.ts";
import { attemptRoutes } from "./attempts.ts";
import { dashboardOverviewRoutes } from "./dashboard-overview.ts";
import { dashboardQuestionRoutes } from "./dashboard-questions.ts";
import { dashboardRequestRoutes } from "./dashboard-requests.ts";
import { dashboardRubricRoutes } from "./dashboard-rubric.ts";
import { datasetRoutes } from "./datasets.ts";
import { devSignInRoutes } from "./dev-sign-in.ts";
import { gradingRoutes } from "./grading.ts";
import { ltiApiRoutes } from "./lti-api.ts";
import { openApiRoutes } from "./openapi.ts";
import { placementRoutes } from "./placements.ts";
import { quizImageRoutes } from "./quiz-images.ts";
import { quizRoutes } from "./quizzes.ts";
import { renderRoutes } from "./render.ts";
import { sessionRoutes } from "./session.ts";
import { statisticsRoutes } from "./statistics.ts";
import { surveyRoutes } from "./survey.ts";
import { studentTagRoutes } from "./student-tags.ts";

export function apiRoutes(ctx: AppContext): Router {
  const router = Router();
  router.use(sessionRoutes(ctx));
  router.use(devSignInRoutes(ctx));
  router.use(quizRoutes(ctx));
  router.use(placementRoutes(ctx));
  router.use(attemptRoutes(ctx));
  router.use(gradingRoutes(ctx));
  router.use(quizImageRoutes(ctx));
  router.use(openApiRoutes(ctx));
  router.use(renderRoutes(ctx));
  router.use(datasetRoutes(ctx));
  router.use(ltiApiRoutes(ctx));
  router.use(dashboardOverviewRoutes(ctx));
  router.use(dashboardQuestionRoutes(ctx));
  router.use(dashboardRequestRoutes(ctx));
  router.use(dashboardRubricRoutes(ctx));
  router.use(statisticsRoutes(ctx));
  router.use(surveyRoutes(ctx));
  router.use(studentTagRoutes(ctx));
  return router;
}
