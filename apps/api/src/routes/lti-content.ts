// What an LTI launch can land on besides the web app: the deep-linking picker (/lti/deep-link), the set-up page
// of a link that opens nothing yet (/lti/link-setup) and the students' "not ready" page (/lti/pending). Each is
// carried by a token signed with the tool's key, so it works without cookies.
import express, { Router, type Request, type Response } from "express";
import type { AppContext } from "../context.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";
import { LaunchError } from "../lti/claims.ts";
import { datasetChoices, findContent, quizChoices, type QuizRefusal } from "../lti/content.ts";
import { lmsFrameAncestors } from "../lti/frame-ancestors.ts";
import {
  contentItems,
  deepLinkingResponse,
  parsePick,
  readDeepLinkToken,
  readLinkSetupToken,
  type ContentPick,
} from "../lti/deep-linking.ts";
import { saveAgsEndpoints, targetOf } from "../lti/launch.ts";
import { sendLaunchError } from "../lti/pages/error-page.ts";
import { sendPending } from "../lti/pages/launch-pages.ts";
import { sendDeepLinkReturn, sendPicker } from "../lti/pages/picker-page.ts";
import { toolUrls } from "../lti/tool-url.ts";

const str = (v: unknown) => (typeof v === "string" ? v : "");

const picksOf = (body: Record<string, unknown>): ContentPick[] => {
  const raw = body["pick"];
  const values = Array.isArray(raw) ? raw : raw === undefined ? [] : [raw];
  return values.flatMap((v) => (typeof v === "string" ? (parsePick(v) ?? []) : []));
};

/** The session handoff fragment, passed through only in its exact shape. */
const handoffOf = (body: Record<string, unknown>) => {
  const h = body["hash"];
  return typeof h === "string" && /^#vv_session=[A-Za-z0-9_-]{20,100}$/.test(h) ? h : "";
};

export function ltiContentRoutes(ctx: AppContext): Router {
  const router = Router();
  const form = express.urlencoded({ extended: false, limit: "64kb" });
  // The course's own published quizzes are offered only in that course (lti/content.ts).
  const choices = async (courseId: string) => ({
    quizzes: await quizChoices(ctx.db(), courseId),
    datasets: await datasetChoices(ctx.config, { db: ctx.db(), courseId }),
  });

  const showDeepLinkPicker = async (res: Response, token: string, error?: string) => {
    const request = await readDeepLinkToken(ctx.db(), token);
    if (!request.acceptTypes.includes("ltiResourceLink"))
      throw new LaunchError(
        "invalid_claims",
        "This place in your LMS does not accept LTI links (its deep linking request excludes ltiResourceLink).",
        "Add VolumeVisual from a place that accepts external tool links, such as a module or an assignment.",
      );
    const c = await choices(request.courseId);
    sendPicker(res, {
      heading: request.title ? `Add VolumeVisual: ${request.title}` : "Add VolumeVisual to your course",
      intro: request.acceptMultiple
        ? "Choose one or more activities. Each becomes a link in your course."
        : "Choose the activity this link opens.",
      action: "/lti/deep-link",
      token,
      multiple: request.acceptMultiple,
      submitLabel: "Add to course",
      cancelLabel: "Cancel",
      ...c,
      ...(error !== undefined && { error }),
    });
  };

  const guard = (fn: (req: Request, res: Response) => Promise<void>) => async (req: Request, res: Response) => {
    try {
      await fn(req, res);
    } catch (err) {
      if (err instanceof LaunchError) sendLaunchError(res, err);
      else throw err;
    }
  };

  // The pickers change the course (they add activities), so only the LMSs may frame them.
  router.use(["/deep-link", "/link-setup"], async (_req, res, next) => {
    res.locals["frameAncestors"] = await lmsFrameAncestors(ctx.db());
    next();
  });
  router.get(
    "/deep-link",
    guard(async (req, res) => showDeepLinkPicker(res, str(req.query["t"]))),
  );
  router.post(
    "/deep-link",
    form,
    guard(async (req, res) => {
      const body = (req.body ?? {}) as Record<string, unknown>;
      const token = str(body["t"]);
      const request = await readDeepLinkToken(ctx.db(), token);
      const cancelled = body["cancel"] !== undefined;
      const picks = cancelled ? [] : picksOf(body);
      if (!cancelled && picks.length === 0) return showDeepLinkPicker(res, token, "Choose at least one activity.");
      if (!request.acceptMultiple && picks.length > 1)
        return showDeepLinkPicker(res, token, "Choose only one activity here.");
      const items = contentItems(picks, await choices(request.courseId), request, toolUrls(req, ctx.config).launch);
      const jwt = await deepLinkingResponse(
        ctx.db(),
        request,
        items,
        cancelled ? undefined : `Added ${items.length} VolumeVisual ${items.length === 1 ? "activity" : "activities"}.`,
      );
      ctx.log.info({ courseId: request.courseId, items: items.length }, "deep linking response");
      sendDeepLinkReturn(
        res,
        request.returnUrl,
        jwt,
        cancelled ? "Nothing was added." : `Adding ${items.length} item(s).`,
      );
    }),
  );

  const showSetup = async (res: Response, token: string, error?: string) => {
    const setup = await readLinkSetupToken(ctx.db(), token);
    sendPicker(res, {
      heading: setup.title ? `Set up “${setup.title}”` : "Set up this VolumeVisual link",
      intro: "This link does not open anything yet. Choose what your students see when they open it.",
      action: "/lti/link-setup",
      token,
      multiple: false,
      submitLabel: "Use for this link",
      ...(await choices(setup.courseId)),
      ...(error !== undefined && { error }),
    });
  };
  router.get(
    "/link-setup",
    guard(async (req, res) => showSetup(res, str(req.query["t"]))),
  );
  router.post(
    "/link-setup",
    form,
    guard(async (req, res) => {
      const body = (req.body ?? {}) as Record<string, unknown>;
      const token = str(body["t"]);
      const setup = await readLinkSetupToken(ctx.db(), token);
      const db = ctx.db();
      const enrollment = await db.enrollment.findUnique({
        where: { userId_courseId: { userId: setup.userId, courseId: setup.courseId } },
      });
      if (enrollment?.role !== "instructor")
        throw new LaunchError("not_instructor", "Only the course's instructors can set up this link.", "", 403);
      const pick = picksOf(body)[0];
      if (!pick) return showSetup(res, token, "Choose an activity.");
      const refusal: { reason?: QuizRefusal } = {};
      const content = await findContent(
        db,
        ctx.config,
        pick.kind === "quiz" ? { quizId: pick.id } : { datasetId: pick.id },
        setup.courseId,
        refusal,
      );
      if (!content)
        return showSetup(
          res,
          token,
          refusal.reason === "other_course"
            ? "That quiz belongs to another course; duplicate it into this course first."
            : refusal.reason === "unpublished"
              ? "That quiz is not published yet; publish it first, or choose another."
              : "That activity is no longer installed; choose another.",
        );
      const placement = await retryOnUniqueViolation(() =>
        db.resourceLink.upsert({
          where: { courseId_resourceLinkId: { courseId: setup.courseId, resourceLinkId: setup.resourceLinkId } },
          create: {
            courseId: setup.courseId,
            resourceLinkId: setup.resourceLinkId,
            kind: content.kind,
            title: setup.title || content.title,
            quizId: content.kind === "quiz" ? content.quizId : null,
            datasetId: content.kind === "study" ? content.datasetId : null,
          },
          update: {},
          select: { id: true, kind: true, datasetId: true },
        }),
      );
      if (setup.ags) await saveAgsEndpoints(db, placement.id, setup.ags);
      res.redirect(303, targetOf(placement, "instructor") + handoffOf(body));
    }),
  );

  router.get("/pending", (_req, res) => sendPending(res));
  return router;
}
