// Installing the tool: /lti/register (LTI Dynamic Registration 1.0), /lti/canvas.json (the Canvas developer-key
// configuration) and /lti/moodle (every value a Moodle administrator pastes by hand).
import express, { Router, type Request } from "express";
import type { AppContext } from "../context.ts";
import { adminTokenValid, consumeAdminToken, isAdmin } from "../lti/admin-auth.ts";
import {
  sendMoodleSetup,
  sendRegistrationConfirm,
  sendRegistrationDone,
  sendRegistrationError,
} from "../lti/pages/setup-pages.ts";
import {
  fetchPlatformConfiguration,
  registerWithPlatform,
  registrationFetchPolicy,
  RegistrationError,
} from "../lti/registration.ts";
import { originOf, SELF_FRAME } from "../lti/frame-ancestors.ts";
import { canvasConfiguration } from "../lti/tool-config.ts";
import { toolUrls } from "../lti/tool-url.ts";

const str = (v: unknown) => (typeof v === "string" ? v : "");

/**
 * The registration pages live in the registering LMS's window or frame (Dynamic Registration 1.0 section 3.7): the
 * origin of the configuration it names may frame them (cloud Canvas's registration window may be on any of its
 * hosts), nobody else.
 */
function registrationFrameAncestors(configUrl: string): string {
  const origin = originOf(configUrl);
  if (!origin) return SELF_FRAME;
  return `${SELF_FRAME} ${origin}${new URL(origin).hostname.endsWith(".instructure.com") ? " https://*.instructure.com" : ""}`;
}

/** A POST from another site (a form aimed at us from elsewhere) is refused. */
function sameOrigin(req: Request): boolean {
  const site = req.get("sec-fetch-site");
  if (site) return site === "same-origin";
  const origin = req.get("origin");
  return !origin || (URL.canParse(origin) && new URL(origin).host === req.get("host"));
}

export function ltiSetupRoutes(ctx: AppContext): Router {
  const router = Router();
  const form = express.urlencoded({ extended: false, limit: "32kb" });
  const policy = registrationFetchPolicy(ctx.config);

  const admitted = async (invite: string): Promise<string | null> => {
    const mode = ctx.config.ltiRegistration;
    if (mode === "off")
      return "Dynamic registration is turned off on this VolumeVisual server; an administrator can add your LMS by hand.";
    if (mode === "invite" && !(invite && (await adminTokenValid(ctx.db(), invite, "registration"))))
      return "This registration link is not valid (registration is by invite, and invites are good once, for 7 days). Ask the VolumeVisual administrator for a new one.";
    return null;
  };

  router.get("/register", async (req, res) => {
    const configUrl = str(req.query["openid_configuration"]);
    res.locals["frameAncestors"] = registrationFrameAncestors(configUrl);
    const registrationToken = str(req.query["registration_token"]);
    const invite = str(req.query["invite"]);
    const refused = await admitted(invite);
    if (refused) return sendRegistrationError(res, refused, 403);
    if (!configUrl)
      return sendRegistrationError(
        res,
        "This is VolumeVisual's dynamic registration URL: paste it into your LMS (for Moodle: “Tool URL” under Manage tools), which opens it with its configuration.",
      );
    try {
      const config = await fetchPlatformConfiguration(configUrl, registrationToken || undefined, policy);
      sendRegistrationConfirm(res, { config, configUrl, registrationToken, invite, urls: toolUrls(req, ctx.config) });
    } catch (err) {
      if (err instanceof RegistrationError) sendRegistrationError(res, err.message, 502);
      else throw err;
    }
  });

  router.post("/register", form, async (req, res) => {
    if (!sameOrigin(req))
      return sendRegistrationError(res, "Registration must be confirmed on VolumeVisual's own page.", 403);
    const body = (req.body ?? {}) as Record<string, unknown>;
    res.locals["frameAncestors"] = registrationFrameAncestors(str(body["openid_configuration"]));
    const invite = str(body["invite"]);
    const refused = await admitted(invite);
    if (refused) return sendRegistrationError(res, refused, 403);
    try {
      const configUrl = str(body["openid_configuration"]);
      const token = str(body["registration_token"]) || undefined;
      const config = await fetchPlatformConfiguration(configUrl, token, policy);
      if (ctx.config.ltiRegistration === "invite" && !(await consumeAdminToken(ctx.db(), invite, "registration")))
        return sendRegistrationError(res, "This registration link was used already.", 403);
      const platform = await registerWithPlatform(ctx.db(), config, token, toolUrls(req, ctx.config), policy);
      ctx.log.info({ issuer: platform.issuer, clientId: platform.clientId }, "LMS registered by dynamic registration");
      sendRegistrationDone(res, platform);
    } catch (err) {
      if (err instanceof RegistrationError) sendRegistrationError(res, err.message, 502);
      else throw err;
    }
  });

  router.get("/canvas.json", (req, res) => {
    res.setHeader("Cache-Control", "no-cache");
    res.json(canvasConfiguration(toolUrls(req, ctx.config)));
  });

  router.get("/moodle", async (req, res) => {
    res.locals["frameAncestors"] = SELF_FRAME;
    sendMoodleSetup(res, toolUrls(req, ctx.config), {
      admin: await isAdmin(ctx.db(), req),
      registrationOpen: ctx.config.ltiRegistration === "open",
    });
  });
  return router;
}
