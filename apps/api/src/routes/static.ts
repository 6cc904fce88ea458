// The built web app, served from apps/web/dist with long-lived caching for hashed assets and a fallback to
// index.html for client-side routes. The page gets a Content-Security-Policy that allows what the built app uses and
// nothing more: its own scripts (Vite writes no inline script), module workers from its own files, styles from its
// own stylesheets (React sets style props through the CSSOM, which CSP does not govern), images from the API and
// data: URLs (small assets Vite inlines), fetches to this origin; WebGL needs nothing. An LMS may frame it
// (lti/frame-ancestors.ts).
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";
import express, { Router } from "express";
import type { AppContext } from "../context.ts";
import { lmsFrameAncestors, SELF_FRAME } from "../lti/frame-ancestors.ts";

export const webDist = fileURLToPath(new URL("../../../web/dist/", import.meta.url));

// 'wasm-unsafe-eval' lets the page compile WebAssembly (meshoptimizer's mesh decoder, apps/web study/data/
// mesh-worker.ts) and nothing else: eval and inline scripts stay refused.
export const WEB_APP_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self'; style-src 'self'; img-src 'self' data: blob:; " +
  "font-src 'self' data:; connect-src 'self'; media-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'";

export function webAppRoutes(ctx: Pick<AppContext, "db" | "hasDb">): Router {
  const router = Router();
  router.use(
    "/assets",
    express.static(`${webDist}assets`, { immutable: true, maxAge: "365d", index: false, fallthrough: false }),
  );
  // The page itself only goes out through the route below, with its policy.
  router.get("/index.html", (_req, res) => res.redirect(301, "/"));
  router.use(express.static(webDist, { index: false, maxAge: 0 }));
  router.get(/^\/(?!api\/|lti\/|datasets\/).*/, async (req, res, next) => {
    if (!req.accepts("html")) {
      next();
      return;
    }
    const index = `${webDist}index.html`;
    if (!existsSync(index)) {
      res.status(503).type("text").send("The web app is not built yet: run `npm start` (or `npm run build`).");
      return;
    }
    // While the database starts (or cannot answer), the registrations are unknown: this origin only, until then.
    const ancestors = ctx.hasDb ? await lmsFrameAncestors(ctx.db()).catch(() => SELF_FRAME) : SELF_FRAME;
    res.setHeader("Content-Security-Policy", `${WEB_APP_CSP}; frame-ancestors ${ancestors}`);
    res.setHeader("Cache-Control", "no-cache");
    res.sendFile(index);
  });
  return router;
}
