// Grading one question across students (the web app's /placements/<id>/grading/<questionId>): the queue in the
// placement's stable random order with progress and groups of identical answers, one answer with the values each
// criterion checked, accepting the grader's score, and one score for a group. Staff only; a placement of another
// course is 404. In anonymous grading a TA's replies name students by alias only (dashboard/queue.ts).
import {
  GradingAnswerSchema,
  GroupScoreInputSchema,
  GroupScoreResultSchema,
  QuestionIdSchema,
  QuestionQueueSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { gradingAnswer } from "../dashboard/answer-view.ts";
import { acceptScore, questionQueue, scoreGroup } from "../dashboard/queue.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";
import { placementFor } from "../quiz/access.ts";

const STAFF = ["ta", "instructor"] as const;
const PlacementQuestion = z.object({ placementId: z.uuid(), questionId: QuestionIdSchema });
const PlacementAnswer = PlacementQuestion.extend({ attemptId: z.uuid() });

// Response schemas are named components of /api/openapi.json (http/openapi.ts).
for (const [schema, id] of [
  [QuestionQueueSchema, "QuestionQueue"],
  [GradingAnswerSchema, "GradingAnswer"],
  [GroupScoreResultSchema, "GroupScoreResult"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function dashboardQuestionRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/questions/:questionId/queue",
    tag: "grading",
    summary:
      "One question across students: each one's latest submitted attempt in a stable random order, reviewed or not, and groups of identical answers",
    access: STAFF,
    params: PlacementQuestion,
    responses: { 200: QuestionQueueSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await questionQueue(db(), auth, p, params.questionId) };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/questions/:questionId/answers/:attemptId",
    tag: "grading",
    summary: "One answer to grade: the question, the answer, its score, and the answer's values each criterion checks",
    access: STAFF,
    params: PlacementAnswer,
    responses: { 200: GradingAnswerSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return {
        status: 200 as const,
        body: await gradingAnswer(db(), auth, p, params.attemptId, params.questionId),
      };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/questions/:questionId/answers/:attemptId/accept",
    tag: "grading",
    summary: "Accept the grader's score of an answer: marked reviewed by you, points and source unchanged",
    access: STAFF,
    params: PlacementAnswer,
    responses: { 200: GradingAnswerSchema },
    errors: [404, 409],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await acceptScore(db(), auth, p, params.attemptId, params.questionId);
      return {
        status: 200 as const,
        body: await gradingAnswer(db(), auth, p, params.attemptId, params.questionId),
      };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/questions/:questionId/group-score",
    tag: "grading",
    summary: "Score several answers of a question at once (a group of identical answers): all or none",
    access: STAFF,
    params: PlacementQuestion,
    body: GroupScoreInputSchema,
    responses: { 200: GroupScoreResultSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await scoreGroup(db(), auth, p, params.questionId, body) };
    },
  });
  return router;
}
