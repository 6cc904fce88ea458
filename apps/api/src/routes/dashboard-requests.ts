// The grading dashboard's answer revisions (staff step through every saved version of an answer) and students'
// regrade requests (a student asks after release; staff see the placement's queue, resolve or escalate), all
// declared with defineRoute (apps/api/src/dashboard/revisions.ts, regrade-requests.ts).
import {
  AnswerRevisionListSchema,
  EscalateRegradeRequestSchema,
  NewRegradeRequestSchema,
  QuestionIdSchema,
  RegradeRequestListSchema,
  RegradeRequestQueueSchema,
  RegradeRequestSchema,
  ResolveRegradeRequestSchema,
  StaffRegradeRequestSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import {
  attemptRegradeRequests,
  createRegradeRequest,
  escalateRegradeRequest,
  regradeRequestQueue,
  resolveRegradeRequest,
  staffRegradeRequest,
} from "../dashboard/regrade-requests.ts";
import { answerRevisions } from "../dashboard/revisions.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";

const STAFF = ["ta", "instructor"] as const;
const Attempt = z.object({ attemptId: z.uuid() });
const AttemptQuestion = Attempt.extend({ questionId: QuestionIdSchema });
const Placement = z.object({ placementId: z.uuid() });
const Request = z.object({ requestId: z.uuid() });

// The replies' names in /api/openapi.json (components.schemas).
for (const [schema, id] of [
  [AnswerRevisionListSchema, "AnswerRevisionList"],
  [RegradeRequestSchema, "RegradeRequest"],
  [RegradeRequestListSchema, "RegradeRequestList"],
  [RegradeRequestQueueSchema, "RegradeRequestQueue"],
  [StaffRegradeRequestSchema, "StaffRegradeRequest"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

export function dashboardRequestRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/questions/:questionId/revisions",
    tag: "grading",
    summary: "Every saved version of one answer, oldest first, with what each changed, and the all-at-once flag",
    access: STAFF,
    params: AttemptQuestion,
    responses: { 200: AnswerRevisionListSchema },
    errors: [404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: await answerRevisions(db(), auth, params.attemptId, params.questionId),
    }),
  });

  defineRoute(ctx, router, {
    method: "post",
    path: "/attempts/:attemptId/regrade-requests",
    tag: "regrade-requests",
    summary: "The attempt's student asks for a regrade of one released question (optionally one criterion)",
    description:
      "409 `not_released` before the question's score is released, 409 `regrade_request_open` while another " +
      "request for the question waits, 400 `unknown_criterion` for a criterion the question does not have.",
    access: ["student"],
    params: Attempt,
    body: NewRegradeRequestSchema,
    responses: { 201: RegradeRequestSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => ({
      status: 201 as const,
      body: await createRegradeRequest(db(), auth, params.attemptId, body),
    }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/regrade-requests",
    tag: "regrade-requests",
    summary: "The attempt's regrade requests with their status and reply (its student, or staff)",
    access: ["student", "ta", "instructor"],
    params: Attempt,
    responses: { 200: RegradeRequestListSchema },
    errors: [404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: { requests: await attemptRegradeRequests(db(), auth, params.attemptId) },
    }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/regrade-requests",
    tag: "regrade-requests",
    summary: "The placement's regrade requests with counts (open, escalated, resolved) and each question's score",
    access: STAFF,
    params: Placement,
    responses: { 200: RegradeRequestQueueSchema },
    errors: [404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: await regradeRequestQueue(db(), auth, params.placementId),
    }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/regrade-requests/:requestId/resolve",
    tag: "regrade-requests",
    summary: "Answer a regrade request, optionally with a new score for the question or its criterion",
    description:
      "An escalated request: instructors only (403 for a TA). 409 `already_resolved` for a resolved one. A new " +
      "score goes through the score history with the request's id, and a released attempt's new total to the LMS.",
    access: STAFF,
    params: Request,
    body: ResolveRegradeRequestSchema,
    responses: { 200: StaffRegradeRequestSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      await resolveRegradeRequest(db(), auth, params.requestId, body);
      return { status: 200 as const, body: await staffRegradeRequest(db(), auth, params.requestId) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/regrade-requests/:requestId/escalate",
    tag: "regrade-requests",
    summary: "Pass an open regrade request to the instructor, with a note",
    access: STAFF,
    params: Request,
    body: EscalateRegradeRequestSchema,
    responses: { 200: StaffRegradeRequestSchema },
    errors: [404, 409],
    handler: async ({ auth, params, body }) => {
      await escalateRegradeRequest(db(), auth, params.requestId, body.note);
      return { status: 200 as const, body: await staffRegradeRequest(db(), auth, params.requestId) };
    },
  });
  return router;
}
