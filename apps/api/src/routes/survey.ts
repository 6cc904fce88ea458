// The placement survey: the installed surveys staff may attach, attaching and removing one (instructors; TAs may
// read the settings), what anyone in the course sees of it, and a student's response. The rules (named and
// anonymous responses, closing, "before" and "after") are in survey/placement-survey.ts and docs/survey.md.
import {
  PlacementSurveyInputSchema,
  PlacementSurveySchema,
  SurveyCatalogueSchema,
  SurveyResponseInputSchema,
  SurveyViewSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { placementFor } from "../quiz/access.ts";
import {
  deleteSurvey,
  putSurveySettings,
  respond,
  surveyCatalogue,
  surveySettings,
  surveyView,
} from "../survey/placement-survey.ts";
import { AttachedSurveySchema } from "./api-schemas.ts";

const ALL = ["student", "ta", "instructor"] as const;
const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });
const DeleteQuery = z.object({
  confirm: z.enum(["0", "1"]).default("0").describe("1 deletes the survey's responses with it"),
});

export function surveyRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/surveys",
    tag: "surveys",
    summary: "The installed surveys (surveys/*.yaml) staff may attach to a placement",
    access: STAFF,
    responses: { 200: SurveyCatalogueSchema },
    handler: () => ({ status: 200 as const, body: surveyCatalogue(ctx.log) }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/survey/settings",
    tag: "surveys",
    summary: "The placement's survey as attached, with its response count (null when none)",
    access: STAFF,
    params: Placement,
    responses: { 200: AttachedSurveySchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await surveySettings(db(), p.id) };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/placements/:placementId/survey/settings",
    tag: "surveys",
    summary: "Attach a survey to the placement, or change its position, requirement, anonymity or closing time",
    description:
      "Attaching stores a copy of the installed survey. Once someone responded, the survey and `anonymous` cannot " +
      "change (409).",
    access: ["instructor"],
    params: Placement,
    body: PlacementSurveyInputSchema,
    responses: { 200: PlacementSurveySchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await putSurveySettings(db(), p.id, body) };
    },
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: "/placements/:placementId/survey/settings",
    tag: "surveys",
    summary: "Remove the placement's survey",
    description: "With responses it answers 409 unless `?confirm=1`, which deletes them too.",
    access: ["instructor"],
    params: Placement,
    query: DeleteQuery,
    responses: { 204: null },
    errors: [404, 409],
    handler: async ({ auth, params, query }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await deleteSurvey(db(), p.id, query.confirm === "1");
      return { status: 204 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/survey",
    tag: "surveys",
    summary: "The placement's survey, its rules, and (named surveys) my own answers",
    access: ALL,
    params: Placement,
    responses: { 200: SurveyViewSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await surveyView(db(), auth, p.id) };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/placements/:placementId/survey/response",
    tag: "surveys",
    summary: "Send my answers to the placement's survey (named: again to edit them, until it closes)",
    description:
      "An anonymous survey takes one response per student, stored without any link to them (409 " +
      "`already_responded` for a second). 409 also once the survey closed, and for an `after` survey before the " +
      "student submitted an attempt.",
    access: ["student"],
    params: Placement,
    body: SurveyResponseInputSchema,
    responses: { 200: SurveyViewSchema },
    errors: [400, 404, 409],
    handler: async ({ auth, params, body }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await respond(db(), auth, p.id, body.answers) };
    },
  });
  return router;
}
