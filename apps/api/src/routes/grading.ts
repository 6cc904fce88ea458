// The automatic grader as staff see it: the queue of a placement (waiting, running, failed with reasons, the last
// hour's timings), retrying failed jobs, a question's score history, and regrades with their preview; and the
// grader's three images of an answer (the student's render, the reference, their difference) as PNG, for staff
// always and for the attempt's student after release (a binary body the handler writes). Every route is declared with
// defineRoute.
import {
  GradingStatusSchema,
  QuestionIdSchema,
  RegradeListSchema,
  NewRegradeSchema,
  RegradeSchema,
  RetryResultSchema,
  ScoreHistorySchema,
} from "@volumevisual/quiz-schema";
import { Router, type Request, type Response } from "express";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { forbidden, notFound } from "../http/errors.ts";
import { applyRegrade, cancelRegrade, createRegrade, regradeList, regradeView } from "../grading/regrade.ts";
import { gradingStatus, retryJobs } from "../grading/status.ts";
import { attemptFor, isStaff, placementFor } from "../quiz/access.ts";
import { scoreHistory } from "../quiz/grading.ts";
import { GRADED_IMAGE_NAMES, parseStoredImages } from "../quiz/score-views.ts";

const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });
const PlacementRegrade = Placement.extend({ regradeId: z.uuid() });
const Job = z.object({ jobId: z.uuid() });
const AttemptQuestion = z.object({ attemptId: z.uuid(), questionId: QuestionIdSchema });
const ImageParams = AttemptQuestion.extend({ name: z.enum(GRADED_IMAGE_NAMES) });
/** `v`: the start of the image's content hash, as the score's image URLs carry it (cached for good when current). */
const ImageQuery = z.object({ v: z.string().max(64).optional() });

export function gradingRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/grading",
    tag: "grading",
    summary: "The automatic grader's queue for this placement: waiting, running, failed (with reasons), timings",
    access: STAFF,
    params: Placement,
    responses: { 200: GradingStatusSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await gradingStatus(db(), p.id) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/grading/retry",
    tag: "grading",
    summary: "Grade every failed answer of this placement again",
    access: STAFF,
    params: Placement,
    responses: { 200: RetryResultSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await retryJobs(db(), { placementId: p.id }) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/grading-jobs/:jobId/retry",
    tag: "grading",
    summary: "Grade a failed answer again",
    access: STAFF,
    params: Job,
    responses: { 200: RetryResultSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const job = await db().gradingJob.findUnique({
        where: { id: params.jobId },
        select: { attempt: { select: { resourceLink: { select: { courseId: true } } } } },
      });
      if (!job || job.attempt.resourceLink.courseId !== auth.courseId) throw notFound("No such grading job.");
      return { status: 200 as const, body: await retryJobs(db(), { ids: [params.jobId] }) };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/questions/:questionId/history",
    tag: "grading",
    summary: "Every change of a question's score: who or what, when, old to new, why",
    access: STAFF,
    params: AttemptQuestion,
    responses: { 200: ScoreHistorySchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const a = await attemptFor(db(), auth, params.attemptId);
      return { status: 200 as const, body: await scoreHistory(db(), a.id, params.questionId) };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/regrades",
    tag: "grading",
    summary: "This placement's regrades, and questions whose rubric or key changed since its answers were graded",
    access: STAFF,
    params: Placement,
    responses: { 200: RegradeListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await regradeList(db(), p) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/regrades",
    tag: "grading",
    summary: "Preview a regrade of one question (or all) with a quiz version's rubrics and keys; nothing changes yet",
    access: STAFF,
    params: Placement,
    body: NewRegradeSchema,
    responses: { 201: RegradeSchema },
    errors: [400, 404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const id = await createRegrade(db(), auth, p, body);
      return { status: 201 as const, body: await regradeView(db(), p.id, id) };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/regrades/:regradeId",
    tag: "grading",
    summary: "A regrade's preview: each answer's old and new score, which change, and which a person's score keeps",
    access: STAFF,
    params: PlacementRegrade,
    responses: { 200: RegradeSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await regradeView(db(), p.id, params.regradeId) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/regrades/:regradeId/apply",
    tag: "grading",
    summary: "Apply a ready regrade: write the previewed scores (never over a person's), with their history",
    access: ["instructor"],
    params: PlacementRegrade,
    responses: { 200: RegradeSchema },
    errors: [404, 409],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await applyRegrade(db(), auth, p.id, params.regradeId);
      return { status: 200 as const, body: await regradeView(db(), p.id, params.regradeId) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/regrades/:regradeId/cancel",
    tag: "grading",
    summary: "Cancel a regrade that has not been applied",
    access: ["instructor"],
    params: PlacementRegrade,
    responses: { 200: RegradeSchema },
    errors: [404, 409],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await cancelRegrade(db(), p.id, params.regradeId);
      return { status: 200 as const, body: await regradeView(db(), p.id, params.regradeId) };
    },
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/questions/:questionId/images/:name.png",
    tag: "grading",
    summary: "One of the grader's images of an answer: the student's render, the reference, or their difference",
    description: "Staff always; the attempt's student once the question's score is released. `?v=` names the content.",
    access: ["student", "ta", "instructor"],
    params: ImageParams,
    query: ImageQuery,
    responses: { 200: { binary: "image/png" } },
    errors: [404],
    etag: true,
    handler: ({ auth, params, query, req, res }) => graderImage(auth, params, query.v, req, res),
  });
  async function graderImage(
    auth: Auth,
    p: z.output<typeof ImageParams>,
    version: string | undefined,
    req: Request,
    res: Response,
  ): Promise<{ status: 200; body: undefined }> {
    const attempt = await attemptFor(db(), auth, p.attemptId);
    const score = await db().questionScore.findUnique({
      where: { attemptId_questionId: { attemptId: attempt.id, questionId: p.questionId } },
      select: { images: true, releasedAt: true },
    });
    // A question released on its own (dashboard/release.ts) shows its images with its score.
    if (!isStaff(auth) && !attempt.releasedAt && !score?.releasedAt)
      throw forbidden("The grader's images are shown with your scores, once they are released.");
    const hash = parseStoredImages(score?.images)?.[p.name];
    const image = hash ? await db().gradingImage.findUnique({ where: { hash }, select: { png: true } }) : null;
    if (!hash || !image) throw notFound("The grader has no such image of this answer.");
    const etag = `"${hash}"`;
    res.setHeader("ETag", etag);
    // The URL names the content (?v=), so the image behind it never changes; it stays private to its viewers.
    const current = version !== undefined && hash.startsWith(version);
    res.setHeader("Cache-Control", current ? "private, max-age=31536000, immutable" : "private, no-cache");
    if (req.get("if-none-match") === etag) res.status(304).end();
    else res.status(200).type("image/png").send(Buffer.from(image.png));
    return { status: 200, body: undefined };
  }
  return router;
}
