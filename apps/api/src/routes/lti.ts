// The LTI 1.3 tool endpoints a platform talks to: /lti/login (OIDC login initiation, GET and POST), /lti/launch
// (the redirect URI and default target link), /lti/launch/verify (the end of a cookie-less launch through
// platform storage) and /lti/jwks (the tool's public keys). The content pages, set-up pages and admin pages are
// mounted beside them (lti-content.ts, lti-setup.ts, lti-admin.ts).
import express, { Router, type Request, type Response } from "express";
import { isHttps, setSessionCookie } from "../auth/cookies.ts";
import type { AppContext } from "../context.ts";
import { LaunchError } from "../lti/claims.ts";
import { ANY_FRAME } from "../lti/frame-ancestors.ts";
import { publicJwks } from "../lti/keys.ts";
import { completeLaunch, loginFor, type LoginRecord } from "../lti/launch.ts";
import {
  clearStateCookie,
  parseLoginParams,
  setStateCookie,
  startLogin,
  stateCookieMatches,
  type LoginParams,
} from "../lti/login.ts";
import { sendLaunchError } from "../lti/pages/error-page.ts";
import { html, sendPage } from "../lti/pages/html.ts";
import { sendLoginRelay, sendStorageVerify } from "../lti/pages/launch-pages.ts";
import { startRosterSync } from "../lti/roster.ts";
import { secureContext, toolUrls } from "../lti/tool-url.ts";
import { verifyIdToken } from "../lti/validate.ts";
import { ltiAdminRoutes } from "./lti-admin.ts";
import { ltiContentRoutes } from "./lti-content.ts";
import { ltiSetupRoutes } from "./lti-setup.ts";

/** The login URL again, minus platform storage: opened in a new window, it is first-party there. */
function newWindowLoginUrl(loginUrl: string, p: Omit<LoginParams, "lti_storage_target">): string {
  const url = new URL(loginUrl);
  url.searchParams.set("iss", p.iss);
  url.searchParams.set("login_hint", p.login_hint);
  url.searchParams.set("target_link_uri", p.target_link_uri);
  if (p.lti_message_hint) url.searchParams.set("lti_message_hint", p.lti_message_hint);
  if (p.lti_deployment_id) url.searchParams.set("lti_deployment_id", p.lti_deployment_id);
  if (p.client_id) url.searchParams.set("client_id", p.client_id);
  return url.toString();
}

function retryUrlOf(loginUrl: string, login: LoginRecord): string {
  return newWindowLoginUrl(loginUrl, {
    iss: login.platform.issuer,
    login_hint: login.loginHint,
    target_link_uri: login.targetLinkUri,
    client_id: login.platform.clientId,
    ...(login.messageHint !== null && { lti_message_hint: login.messageHint }),
    ...(login.deploymentHint !== null && { lti_deployment_id: login.deploymentHint }),
  });
}

/** The session token travels in the URL fragment only where the session cookie cannot work (see README). */
const withHandoff = (target: string, token: string) => `${target}#vv_session=${token}`;

export function ltiRoutes(ctx: AppContext): Router {
  const router = Router();
  const form = express.urlencoded({ extended: false, limit: "256kb" });
  // The login and launch pages only relay, and must work in a frame of an LMS page not seen before; the routes
  // mounted below narrow it (lti/frame-ancestors.ts).
  router.use((_req, res, next) => {
    res.locals["frameAncestors"] = ANY_FRAME;
    next();
  });

  const refuse = (req: Request, res: Response, err: LaunchError, newWindowUrl?: string) => {
    ctx.log.warn({ code: err.code, path: req.path, reason: err.message }, "LTI launch refused");
    sendLaunchError(res, err, newWindowUrl ? { newWindowUrl } : {});
  };

  const login = async (req: Request, res: Response) => {
    const urls = toolUrls(req, ctx.config);
    try {
      const params = parseLoginParams(req.method === "POST" ? req.body : req.query);
      const started = await startLogin(ctx.db(), params, urls.launch);
      const secure = secureContext(req, ctx.config);
      setStateCookie(res, started.state, secure);
      // Without platform storage and outside a frame, the classic redirect; otherwise a page that binds the state
      // through platform storage or checks cookies first (Sec-Fetch-Dest tells frames apart where browsers send it).
      if (!started.storageTarget && req.get("sec-fetch-dest") !== "iframe") {
        res.redirect(302, started.authRequestUrl);
        return;
      }
      sendLoginRelay(res, {
        authRequestUrl: started.authRequestUrl,
        authOrigin: started.authOrigin,
        state: started.state,
        storageTarget: started.storageTarget,
        secureCookie: secure,
        newWindowUrl: newWindowLoginUrl(urls.login, params),
      });
    } catch (err) {
      if (err instanceof LaunchError) refuse(req, res, err);
      else throw err;
    }
  };
  router.get("/login", login);
  router.post("/login", form, login);

  router.post("/launch", form, async (req, res) => {
    const urls = toolUrls(req, ctx.config);
    const body = (req.body ?? {}) as Record<string, unknown>;
    let record: LoginRecord | null = null;
    try {
      // OIDC Core 3.2.2.6: the platform may answer with an error instead of a token.
      if (typeof body["error"] === "string")
        throw new LaunchError(
          "invalid_login",
          `The LMS refused the sign-in: ${typeof body["error_description"] === "string" ? body["error_description"] : body["error"]}.`,
          "Sign in to your LMS again and reopen the activity.",
        );
      const login = await loginFor(ctx.db(), body["state"]);
      record = login;
      const idToken = typeof body["id_token"] === "string" ? body["id_token"] : "";
      if (!stateCookieMatches(req, login.state)) {
        const storageTarget =
          login.storageTarget ?? (typeof body["lti_storage_target"] === "string" ? body["lti_storage_target"] : null);
        if (!storageTarget)
          throw new LaunchError(
            "state_not_bound",
            "Your browser did not send back the cookie this launch started with, so VolumeVisual cannot tell it was you.",
            "Third-party cookies are blocked here and the LMS offers no platform storage: open VolumeVisual in its own window.",
          );
        // Verify the token now, so that a forged or broken one fails here with its real reason.
        await verifyIdToken(ctx.db(), idToken, login);
        sendStorageVerify(res, {
          state: login.state,
          idToken,
          authOrigin: new URL(login.platform.authUrl).origin,
          storageTarget,
          verifyUrl: `${urls.launch}/verify`,
          newWindowUrl: retryUrlOf(urls.login, login),
        });
        return;
      }
      const result = await completeLaunch(ctx.db(), ctx.config, login, idToken);
      clearStateCookie(res, login.state, secureContext(req, ctx.config));
      const https = isHttps(req, ctx.config.PUBLIC_URL);
      setSessionCookie(res, result.session.token, result.session.expiresAt, https);
      startRosterSync(ctx, result);
      ctx.log.info({ courseId: result.courseId, role: result.role, type: result.launch.messageType }, "LTI launch");
      // Over plain HTTP the session cookie is SameSite=Lax, which an LMS iframe (a cross-site frame) never sends.
      const handoff = !https && req.get("sec-fetch-dest") === "iframe";
      res.redirect(303, handoff ? withHandoff(result.target, result.session.token) : result.target);
    } catch (err) {
      if (!(err instanceof LaunchError)) throw err;
      refuse(req, res, err, record && err.code === "state_not_bound" ? retryUrlOf(urls.login, record) : undefined);
    }
  });

  router.post("/launch/verify", express.json({ limit: "256kb" }), async (req, res) => {
    const site = req.get("sec-fetch-site");
    if (site && site !== "same-origin") {
      res
        .status(403)
        .json({ error: { code: "forbidden", message: "Only VolumeVisual's own launch page may do this." } });
      return;
    }
    const body = (req.body ?? {}) as Record<string, unknown>;
    try {
      const login = await loginFor(ctx.db(), body["state"]);
      const idToken = typeof body["id_token"] === "string" ? body["id_token"] : "";
      const result = await completeLaunch(ctx.db(), ctx.config, login, idToken);
      setSessionCookie(res, result.session.token, result.session.expiresAt, isHttps(req, ctx.config.PUBLIC_URL));
      startRosterSync(ctx, result);
      ctx.log.info({ courseId: result.courseId, role: result.role, via: "platform storage" }, "LTI launch");
      res.json({ redirect: withHandoff(result.target, result.session.token) });
    } catch (err) {
      if (!(err instanceof LaunchError)) throw err;
      ctx.log.warn({ code: err.code, reason: err.message }, "LTI launch refused");
      res.status(err.status).json({ error: { code: err.code, message: err.message, advice: err.advice } });
    }
  });

  router.get("/launch", (_req, res) => {
    sendPage(res, {
      title: "Launch URL",
      status: 405,
      body: html`<h1>This is VolumeVisual's LTI launch address</h1>
        <p>Your LMS sends launches here. Open VolumeVisual activities from your course instead.</p>`,
    });
  });

  router.get("/jwks", async (_req, res) => {
    res.setHeader("Cache-Control", "public, max-age=300");
    res.json(await publicJwks(ctx.db()));
  });

  router.use(ltiContentRoutes(ctx));
  router.use(ltiSetupRoutes(ctx));
  router.use(ltiAdminRoutes(ctx));
  return router;
}
