// The LTI parts of /api: grade deliveries of a placement (what the LMS has been sent, and what failed) and the
// course roster from the LMS (NRPS). Declared with defineRoute, so they are in the OpenAPI document and the
// authorization matrix.
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { conflict, HttpError } from "../http/errors.ts";
import { GradeDeliveryListSchema, RetryResultSchema, RosterSchema } from "../lti/api-schemas.ts";
import { placementDeliveries, retryNow } from "../lti/deliveries.ts";
import { readRoster, syncRoster, type Roster } from "../lti/roster.ts";
import { ServiceError } from "../lti/services/token.ts";
import { wakeGradeDelivery } from "../lti/start.ts";
import { placementFor } from "../quiz/access.ts";

const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });

const rosterView = (r: Roster) => ({
  syncedAt: r.syncedAt?.toISOString() ?? null,
  error: r.error,
  members: r.members,
});

export function ltiApiRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/grade-deliveries",
    tag: "grading",
    summary: "What the LMS has been sent of each student's grade, and every try (LTI Assignment and Grade Services)",
    access: STAFF,
    params: Placement,
    responses: { 200: GradeDeliveryListSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await placementDeliveries(db(), p.id) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/grade-deliveries/retry",
    tag: "grading",
    summary: "Send every grade the LMS does not have yet again, now",
    access: ["instructor"],
    params: Placement,
    responses: { 200: RetryResultSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const queued = await retryNow(db(), p.id);
      wakeGradeDelivery(db());
      return { status: 200 as const, body: { queued } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/roster",
    tag: "roster",
    summary: "The course roster as the LMS last reported it (LTI Names and Role Provisioning Services)",
    access: STAFF,
    responses: { 200: RosterSchema },
    handler: async ({ auth }) => ({ status: 200 as const, body: rosterView(await readRoster(db(), auth.courseId)) }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/roster/sync",
    tag: "roster",
    summary: "Fetch the roster from the LMS now",
    access: STAFF,
    responses: { 200: RosterSchema },
    errors: [409, 502],
    handler: async ({ auth }) => {
      const lti = await db().ltiContext.findUnique({ where: { courseId: auth.courseId } });
      if (!lti?.membershipsUrl) throw conflict("This course's LMS offers no roster service.", "no_roster_service");
      try {
        await syncRoster(db(), auth.courseId);
      } catch (err) {
        if (err instanceof ServiceError)
          throw new HttpError(502, "lms_failed", `The LMS did not give the roster: ${err.message}`);
        throw err;
      }
      return { status: 200 as const, body: rosterView(await readRoster(db(), auth.courseId)) };
    },
  });
  return router;
}
