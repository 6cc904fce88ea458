// The grading dashboard's overview routes: the placement's students x questions grid, release of one question,
// the course's switch that lets TAs release (instructors only), and the CSV exports (written by the handler, so
// declared as text/csv). Who may release is checked on the server (dashboard/release.ts) for these and for the
// older release routes (routes/placements.ts, routes/attempts.ts); each release is audited in its reply and a log line.
import {
  GradingOverviewQuerySchema,
  GradingOverviewSchema,
  QuestionIdSchema,
  QuestionReleaseResultSchema,
  ReleaseReplySchema,
  TaReleaseSettingSchema,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { gradebookCsv, scoresCsv } from "../dashboard/exports.ts";
import { gradingOverview } from "../dashboard/overview.ts";
import { assertMayRelease, releaseAudit, releaseQuestion, setTaCanRelease } from "../dashboard/release.ts";
import { defineRoute } from "../http/api-route.ts";
import { placementFileStem, sendCsv } from "../http/csv-download.ts";
import { HttpError, notFound } from "../http/errors.ts";
import { named } from "../http/openapi.ts";
import { placementFor, type PlacementRow } from "../quiz/access.ts";
import { placementSettings } from "../quiz/attempts.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { parseOverrides } from "../quiz/settings.ts";

const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });
const PlacementQuestion = Placement.extend({ questionId: QuestionIdSchema });

for (const [schema, id] of [
  [GradingOverviewSchema, "GradingOverview"],
  [QuestionReleaseResultSchema, "QuestionReleaseResult"],
  [TaReleaseSettingSchema, "TaReleaseSetting"],
  [ReleaseReplySchema, "ReleaseReply"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

/** Names are hidden from this caller: TAs under anonymous grading (instructors see names, and may ask otherwise). */
const namesHidden = (auth: Auth, p: PlacementRow, ask?: "show" | "hide") =>
  parseOverrides(p.settings).anonymousGrading === true && (auth.role !== "instructor" || ask === "hide");

export function dashboardOverviewRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/grading-overview",
    tag: "grading",
    summary: "Every student by every question: grading state and points, progress per question, who may release",
    description:
      "Rows are the latest submitted attempt of each student, and roster students who never started. Under " +
      "anonymous grading TAs get aliases; instructors get names unless they ask `names=hide`.",
    access: STAFF,
    params: Placement,
    query: GradingOverviewQuerySchema,
    responses: { 200: GradingOverviewSchema },
    errors: [404],
    handler: async ({ auth, params, query }) => {
      const p = await placementFor(db(), auth, params.placementId);
      return { status: 200 as const, body: await gradingOverview(db(), auth, p, { names: query.names }) };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/placements/:placementId/questions/:questionId/release",
    tag: "grading",
    summary: "Show one question's graded scores and feedback to their students, before the whole attempt",
    description:
      "Attempts whose every question is then released are released as a whole, and their totals go to the LMS. " +
      "Instructors; TAs where the course lets them (403 `release_not_allowed` otherwise).",
    access: STAFF,
    params: PlacementQuestion,
    responses: { 200: QuestionReleaseResultSchema },
    errors: [404],
    handler: async ({ auth, params }) => {
      const p = await placementFor(db(), auth, params.placementId);
      await assertMayRelease(db(), auth);
      const { quizVersionId } = await placementSettings(db(), p);
      if (!(await quizVersion(db(), quizVersionId)).questions.has(params.questionId))
        throw notFound(`This quiz has no question "${params.questionId}".`);
      const at = new Date();
      const result = await releaseQuestion(db(), p.id, params.questionId);
      ctx.log.info(
        { audit: "release", placementId: p.id, questionId: params.questionId, byUserId: auth.userId, ...result },
        "question released",
      );
      return {
        status: 200 as const,
        body: { questionId: params.questionId, ...result, ...releaseAudit(auth, at) },
      };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/course/ta-release",
    tag: "grading",
    summary: "Whether teaching assistants of this course may release scores",
    access: ["instructor"],
    responses: { 200: TaReleaseSettingSchema },
    handler: async ({ auth }) => {
      const c = await db().course.findUniqueOrThrow({ where: { id: auth.courseId }, select: { taCanRelease: true } });
      return { status: 200 as const, body: { taCanRelease: c.taCanRelease } };
    },
  });
  defineRoute(ctx, router, {
    method: "put",
    path: "/course/ta-release",
    tag: "grading",
    summary: "Let this course's teaching assistants release scores, or not",
    access: ["instructor"],
    body: TaReleaseSettingSchema,
    responses: { 200: TaReleaseSettingSchema },
    handler: async ({ auth, body }) => {
      const taCanRelease = await setTaCanRelease(db(), auth.courseId, body.taCanRelease);
      ctx.log.info(
        { audit: "ta-release", courseId: auth.courseId, byUserId: auth.userId, taCanRelease },
        "TA release set",
      );
      return { status: 200 as const, body: { taCanRelease } };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/exports/scores.csv",
    tag: "grading",
    summary: "CSV: one row per student and question (latest submitted attempt) with each criterion's points",
    description:
      "Columns: student, attempt, question, points, max, source, status, criteria (`id:points; ...`), feedback. " +
      "Aliases instead of names where the overview shows aliases to the caller.",
    access: STAFF,
    params: Placement,
    query: GradingOverviewQuerySchema,
    responses: { 200: { binary: "text/csv" } },
    errors: [404],
    handler: async ({ auth, params, query, res }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const text = await scoresCsv(db(), p, { hideNames: namesHidden(auth, p, query.names) });
      sendCsv(res, `${placementFileStem(p)}-scores.csv`, text);
      return { status: 200 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/exports/gradebook.csv",
    tag: "grading",
    summary: "CSV gradebook for an LMS without grade passback: name, email, LMS subject, total, max, percent",
    description:
      "The total is the student's latest released attempt's, as grade passback sends it; empty before release. " +
      "Under anonymous grading only instructors get it (it names everyone).",
    access: STAFF,
    params: Placement,
    responses: { 200: { binary: "text/csv" } },
    errors: [404],
    handler: async ({ auth, params, res }) => {
      const p = await placementFor(db(), auth, params.placementId);
      if (namesHidden(auth, p))
        throw new HttpError(403, "anonymous_grading", "Grading is anonymous here: the gradebook is for instructors.");
      sendCsv(res, `${placementFileStem(p)}-gradebook.csv`, await gradebookCsv(db(), p));
      return { status: 200 as const, body: undefined };
    },
  });
  return router;
}
