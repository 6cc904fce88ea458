// The tool administrator's pages under /lti/admin: platforms and deployments, keys, registration invites and the
// state of grade passback. Its own session (lti/admin-auth.ts), and every change must come from this page itself.
import express, { Router, type Request, type Response } from "express";
import type { AppContext } from "../context.ts";
import type { Db } from "../db/client.ts";
import { consumeAdminToken, createAdminToken, endAdminSession, isAdmin, startAdminSession } from "../lti/admin-auth.ts";
import { listToolKeys, rotateToolKey } from "../lti/keys.ts";
import { sendAdminPage, sendAdminSignIn, type DeliveryHealth } from "../lti/pages/admin-page.ts";
import { NO_FRAME } from "../lti/frame-ancestors.ts";
import { forgetPlatformKeys } from "../lti/platform-jwks.ts";
import {
  addDeployment,
  listPlatforms,
  PlatformError,
  removeDeployment,
  removePlatform,
  savePlatform,
} from "../lti/platforms.ts";
import { secureContext, toolUrls } from "../lti/tool-url.ts";

const str = (v: unknown) => (typeof v === "string" ? v.trim() : "");
const UUID = /^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$/i;

export async function deliveryHealth(db: Db): Promise<DeliveryHealth> {
  const counts = await db.$queryRaw<{ pending: bigint; failing: bigint; delivered: bigint }[]>`
    SELECT count(*) FILTER (WHERE o."deliveredAt" IS NULL AND o."lastError" IS NULL) AS pending,
           count(*) FILTER (WHERE o."deliveredAt" IS NULL AND o."lastError" IS NOT NULL) AS failing,
           count(*) FILTER (WHERE o."deliveredAt" > now() - interval '24 hours') AS delivered
    FROM "GradeOutbox" o JOIN "ResourceLink" r ON r.id = o."resourceLinkId"
    JOIN "LtiContext" c ON c."courseId" = r."courseId"`;
  const failures = await db.gradeOutbox.findMany({
    // A try in progress counts its try from the claim, so a failure is a row that keeps an error.
    where: { deliveredAt: null, lastError: { not: null } },
    orderBy: { nextAttemptAt: "asc" },
    take: 10,
    include: {
      resourceLink: { select: { title: true } },
      attempt: { select: { user: { select: { displayName: true } } } },
    },
  });
  const c = counts[0];
  return {
    pending: Number(c?.pending ?? 0),
    failing: Number(c?.failing ?? 0),
    delivered24h: Number(c?.delivered ?? 0),
    recentFailures: failures.map((f) => ({
      placement: f.resourceLink.title,
      student: f.attempt.user.displayName,
      error: f.lastError ?? "",
      tries: f.tries,
      nextAttemptAt: f.nextAttemptAt,
    })),
  };
}

export function ltiAdminRoutes(ctx: AppContext): Router {
  const router = Router();
  // Nothing frames the administrator's pages: every button on them changes the installation.
  router.use("/admin", (_req, res, next) => {
    res.locals["frameAncestors"] = NO_FRAME;
    next();
  });
  const form = express.urlencoded({ extended: false, limit: "32kb" });
  const db = () => ctx.db();

  const show = async (
    req: Request,
    res: Response,
    extra: { notice?: string; error?: string; invite?: string } = {},
  ) => {
    sendAdminPage(res, {
      urls: toolUrls(req, ctx.config),
      platforms: await listPlatforms(db()),
      keys: await listToolKeys(db()),
      health: await deliveryHealth(db()),
      registration: ctx.config.ltiRegistration,
      ...extra,
    });
  };

  /** Admin session and a same-origin request, or a sign-in page. */
  const admin = async (req: Request, res: Response): Promise<boolean> => {
    const site = req.get("sec-fetch-site");
    if (req.method === "POST" && site && site !== "same-origin") {
      sendAdminSignIn(res, { devSignIn: ctx.config.devSignIn, error: "Changes must come from this page." });
      return false;
    }
    if (await isAdmin(db(), req)) return true;
    sendAdminSignIn(res, { devSignIn: ctx.config.devSignIn });
    return false;
  };

  router.get("/admin", async (req, res) => {
    if (!(await admin(req, res))) return;
    const done = str(req.query["done"]);
    await show(req, res, done ? { notice: done } : {});
  });
  router.get("/admin/sign-in", async (req, res) => {
    if (!(await consumeAdminToken(db(), str(req.query["token"]), "link")))
      return sendAdminSignIn(res, {
        devSignIn: ctx.config.devSignIn,
        error: "This sign-in link is not valid (links are good once, for 15 minutes).",
      });
    await startAdminSession(db(), res, secureContext(req, ctx.config));
    res.redirect(303, "/lti/admin");
  });
  router.post("/admin/dev-sign-in", async (req, res) => {
    if (!ctx.config.devSignIn || req.get("sec-fetch-site") === "cross-site") {
      res.status(404).end();
      return;
    }
    await startAdminSession(db(), res, secureContext(req, ctx.config));
    res.redirect(303, "/lti/admin");
  });
  router.post("/admin/sign-out", async (req, res) => {
    await endAdminSession(db(), req, res);
    res.redirect(303, "/lti/admin");
  });

  const back = (res: Response, notice: string) => res.redirect(303, `/lti/admin?done=${encodeURIComponent(notice)}`);

  router.post("/admin/platforms", form, async (req, res) => {
    if (!(await admin(req, res))) return;
    const b = (req.body ?? {}) as Record<string, unknown>;
    try {
      const p = await savePlatform(db(), {
        issuer: str(b["issuer"]),
        clientId: str(b["clientId"]),
        name: str(b["name"]),
        authUrl: str(b["authUrl"]),
        tokenUrl: str(b["tokenUrl"]),
        jwksUrl: str(b["jwksUrl"]),
        deploymentIds: str(b["deploymentId"]) ? [str(b["deploymentId"])] : [],
        source: "admin",
      });
      forgetPlatformKeys(p.jwksUrl);
      back(res, `Saved ${p.issuer} (client id ${p.clientId}).`);
    } catch (err) {
      if (err instanceof PlatformError) await show(req, res, { error: `Not saved: ${err.message}.` });
      else throw err;
    }
  });
  // Every platform route names a platform by id; anything else is not a platform.
  router.param("id", (req, res, next, id: string) => {
    if (UUID.test(id)) next();
    else res.status(404).type("text").send("No such platform.");
  });
  router.post("/admin/platforms/:id/delete", async (req, res) => {
    if (!(await admin(req, res))) return;
    await removePlatform(db(), String(req.params["id"]));
    back(res, "Platform removed. Its courses, students and grades stay.");
  });
  router.post("/admin/platforms/:id/deployments", form, async (req, res) => {
    if (!(await admin(req, res))) return;
    const id = str((req.body as Record<string, unknown>)["deploymentId"]);
    if (!id) return show(req, res, { error: "Give a deployment id." });
    try {
      await addDeployment(db(), String(req.params["id"]), id);
    } catch (err) {
      if (err instanceof PlatformError) return show(req, res, { error: `Not added: ${err.message}.` });
      throw err;
    }
    back(res, `Deployment ${id} added.`);
  });
  router.post("/admin/platforms/:id/deployments/delete", form, async (req, res) => {
    if (!(await admin(req, res))) return;
    const id = str((req.body as Record<string, unknown>)["deploymentId"]);
    await removeDeployment(db(), String(req.params["id"]), id);
    back(res, `Deployment ${id} removed.`);
  });
  router.post("/admin/keys/rotate", async (req, res) => {
    if (!(await admin(req, res))) return;
    const k = await rotateToolKey(db());
    back(res, `New signing key ${k.kid}; the previous one stays published for 7 days.`);
  });
  router.post("/admin/invites", async (req, res) => {
    if (!(await admin(req, res))) return;
    const { token } = await createAdminToken(db(), "registration");
    await show(req, res, { invite: `${toolUrls(req, ctx.config).register}?invite=${token}` });
  });
  return router;
}
