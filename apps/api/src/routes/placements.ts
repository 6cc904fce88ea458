// Quiz placements in the session's course: what students see before they start, starting an attempt, the
// instructor's settings and accommodations, staff lists of attempts, and release of scores.
import {
  AccommodationInputSchema,
  AccommodationListSchema,
  AccommodationSchema,
  AttemptViewSchema,
  PlacementListSchema,
  PlacementOverridesSchema,
  PlacementSchema,
  QuizSchema,
  ReleaseRequestSchema,
  ReleaseReplySchema,
  StaffAttemptListSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { releaseAttempts } from "../dashboard/release.ts";
import { defineRoute } from "../http/api-route.ts";
import { placementFor } from "../quiz/access.ts";
import { attemptsOf, attemptSummary, attemptView, placementSettings, startAttempt } from "../quiz/attempts.ts";
import {
  coursePlacements,
  deleteAccommodation,
  listAccommodations,
  placementView,
  putAccommodation,
  setOverrides,
  staffAttemptList,
} from "../quiz/placements.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { MyAttemptListSchema } from "./api-schemas.ts";

const ALL = ["student", "ta", "instructor"] as const;
const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });
const PlacementUser = z.object({ placementId: z.uuid(), userId: z.uuid() });

export function placementRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements",
    tag: "placements",
    summary: "The quizzes placed in this course (with my attempts, for students)",
    access: ALL,
    responses: { 200: PlacementListSchema },
    handler: async ({ auth }) => {
      const rows = await coursePlacements(db(), auth.courseId);
      const placements = [];
      for (const p of rows) placements.push(await placementView(db(), auth, p));
      return { status: 200 as const, body: { placements } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId",
    tag: "placements",
    summary: "One quiz placement: settings, and for students their attempts and accommodation",
    access: ALL,
    params: Placement,
    responses: { 200: PlacementSchema },
    errors: [404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: await placementView(db(), auth, await placementFor(db(), auth, params.placementId)),
    }),
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/placements/:placementId/settings",
    tag: "placements",
    summary: "Set the placement's attempts, time limit and due date (applies to running attempts too)",
    description: "A key left out keeps the quiz's own value; null means none (no limit, no due date).",
    access: ["instructor"],
    params: Placement,
    body: PlacementOverridesSchema,
    responses: { 200: PlacementSchema },
    errors: [404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await setOverrides(db(), p.id, body);
      return { status: 200 as const, body: await placementView(db(), auth, await placementFor(db(), auth, p.id)) };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/quiz",
    tag: "placements",
    summary: "The placement's quiz with answer keys, rubrics and reference parameters (staff only)",
    access: STAFF,
    params: Placement,
    responses: { 200: QuizSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const { quizVersionId } = await placementSettings(db(), p);
      return { status: 200 as const, body: (await quizVersion(db(), quizVersionId)).quiz };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/accommodations",
    tag: "placements",
    summary: "Students' extra time and attempts for this placement",
    access: STAFF,
    params: Placement,
    responses: { 200: AccommodationListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: { accommodations: await listAccommodations(db(), p.id) } };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/placements/:placementId/accommodations/:userId",
    tag: "placements",
    summary: "Give a student extra time or attempts (applies to a running attempt too)",
    access: ["instructor"],
    params: PlacementUser,
    body: AccommodationInputSchema,
    responses: { 200: AccommodationSchema },
    errors: [404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await putAccommodation(db(), p, params.userId, body) };
    },
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: "/placements/:placementId/accommodations/:userId",
    tag: "placements",
    summary: "Remove a student's accommodation",
    access: ["instructor"],
    params: PlacementUser,
    responses: { 204: null },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await deleteAccommodation(db(), p, params.userId);
      return { status: 204 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/attempts",
    tag: "grading",
    summary: "Every student's attempts at this placement, with scores (staff only)",
    access: STAFF,
    params: Placement,
    responses: { 200: StaffAttemptListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: { attempts: await staffAttemptList(db(), p.id) } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/my-attempts",
    tag: "attempts",
    summary: "My attempts at this placement (scores only once released)",
    access: ["student"],
    params: Placement,
    responses: { 200: MyAttemptListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const attempts = await attemptsOf(db(), p.id, auth.userId);
      return { status: 200 as const, body: { attempts: attempts.map((a) => attemptSummary(a, false)) } };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/attempts",
    tag: "attempts",
    summary: "Start an attempt, or resume the one running (201 when started, 200 when resumed)",
    access: ["student"],
    params: Placement,
    responses: { 200: AttemptViewSchema, 201: AttemptViewSchema },
    errors: [404, 409],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const { attempt, created } = await startAttempt(db(), auth, p);
      return { status: created ? (201 as const) : (200 as const), body: await attemptView(db(), attempt, false) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/release",
    tag: "grading",
    summary: "Release the scores of fully graded attempts to their students (and to the LMS)",
    access: STAFF,
    params: Placement,
    body: ReleaseRequestSchema,
    description: "Instructors; TAs where the course lets them (403 `release_not_allowed` otherwise).",
    responses: { 200: ReleaseReplySchema },
    errors: [404],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await releaseAttempts(db(), ctx.log, auth, p.id, body.attemptIds) };
    },
  });
  return router;
}
