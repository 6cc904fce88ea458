// Server-rendered images: where the browser has no WebGL2, the app shows this PNG instead of a black canvas. The
// same headless renderer as the grader (@volumevisual/renderer/headless), in a pool of its own (render/render-pools.ts).
//   POST /api/render  { params, mode?, width?, height? }     params: RenderParams of any version
//   GET  /api/render?params=<base64url JSON>&mode=&width=&height=   (for an <img src>)
// Data sets of the shipped catalogue render for anyone (the study component is open to visitors who have not signed
// in), so every request is bounded: a pixel budget and a sampling-rate cap (quiz-schema api/render.ts, 400 beyond
// them), a time budget per render (RENDER_TIMEOUT_SECONDS, then 503), at most RENDER_PER_CLIENT renders running or
// waiting per client (429 with Retry-After), a short queue (503 busy), and a request whose client goes away leaves
// the queue, or stops its render. Volumes made in code (`synthetic:`) need a session. Identical requests are
// answered from a small cache and by ETag.
import { createHash } from "node:crypto";
import {
  RENDER_MAX_SAMPLING_RATE,
  RenderQuerySchema,
  RenderRequestSchema,
  isCourseVolumeId,
  safeMigrateRenderParams,
  type RenderParams,
  type RenderRequest,
} from "@volumevisual/quiz-schema";
import { RenderBusyError, RenderError, type RenderPool } from "@volumevisual/renderer/headless";
import { Router, type Request, type Response } from "express";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { courseOwnsVolume, courseVolumesRoot } from "../course-volumes/service.ts";
import { catalogueRoot } from "../datasets/catalogue-root.ts";
import { defineRoute } from "../http/api-route.ts";
import { HttpError, badRequest, notFound, unauthorized } from "../http/errors.ts";
import { ClientLimiter, clientKey } from "../render/client-limits.ts";
import { createPublicRenderPool } from "../render/render-pools.ts";

/** Renders one client may have running or waiting at once. */
export const RENDER_PER_CLIENT = 2;
const CACHE_ENTRIES = 64;

export function renderRoutes(ctx: AppContext, given?: RenderPool): Router {
  const router = Router();
  const timeoutMs = ctx.config.RENDER_TIMEOUT_SECONDS * 1000;
  const pool =
    given ?? createPublicRenderPool(catalogueRoot(ctx.config.DATASETS_ROOT), timeoutMs, courseVolumesRoot(ctx.config));
  if (!given) ctx.onClose(() => pool.close());
  const cache = new Map<string, Buffer>();
  const limiter = new ClientLimiter(RENDER_PER_CLIENT);
  const done = { status: 200 as const, body: undefined };

  async function answer(req: Request, res: Response, auth: Auth | null, input: RenderRequest) {
    const migrated = safeMigrateRenderParams(input.params);
    if (!migrated.success) throw badRequest(`params: ${migrated.error.message}`, "invalid_params");
    const params: RenderParams = migrated.data;
    if (params.samplingRate > RENDER_MAX_SAMPLING_RATE)
      throw badRequest(
        `params.samplingRate: a server-rendered image samples at most ${RENDER_MAX_SAMPLING_RATE} per step (got ${params.samplingRate}); lower it`,
        "over_budget",
      );
    if (params.dataset.id.startsWith("synthetic:") && !auth)
      throw unauthorized("Sign in first (your session may have expired).");
    // A course's shared volume renders for that course's members only; checked before the cache, which is shared.
    if (
      isCourseVolumeId(params.dataset.id) &&
      !(auth && (await courseOwnsVolume(ctx.db(), auth.courseId, params.dataset.id)))
    )
      throw notFound(`No data set "${params.dataset.id}" in your course.`);
    const key = createHash("sha256")
      .update(JSON.stringify([params, input.mode, input.width, input.height]))
      .digest("base64url");
    const etag = `"${key}"`;
    res.setHeader("ETag", etag);
    res.setHeader("Cache-Control", "private, max-age=86400");
    if (req.get("if-none-match") === etag) {
      res.status(304).end();
      return done;
    }
    let png = cache.get(key) ?? null;
    if (png) cache.delete(key);
    else png = await render(req, res, auth, params, input);
    if (!png) return done; // the client went away
    cache.set(key, png);
    if (cache.size > CACHE_ENTRIES) cache.delete(cache.keys().next().value!);
    res.status(200).type("image/png").send(png);
    return done;
  }

  async function render(
    req: Request,
    res: Response,
    auth: Auth | null,
    params: RenderParams,
    input: RenderRequest,
  ): Promise<Buffer | null> {
    const release = limiter.take(clientKey(req, auth));
    if (!release) {
      res.setHeader("Retry-After", "5");
      throw new HttpError(
        429,
        "too_many_renders",
        `At most ${RENDER_PER_CLIENT} images render for one visitor at a time; wait for one to finish.`,
      );
    }
    const gone = new AbortController();
    const onClose = () => {
      if (!res.writableEnded) gone.abort();
    };
    res.on("close", onClose);
    const started = Date.now();
    try {
      const source = params.dataset.variable
        ? { datasetId: params.dataset.id, variable: params.dataset.variable }
        : { datasetId: params.dataset.id };
      const png = await pool.render(params, source, input.mode, {
        width: input.width,
        height: input.height,
        signal: gone.signal,
      });
      ctx.log.info({ dataset: params.dataset.id, mode: input.mode, ms: Date.now() - started }, "rendered");
      return png;
    } catch (err) {
      if (err instanceof RenderError && err.code === "aborted") {
        ctx.log.info({ dataset: params.dataset.id, ms: Date.now() - started }, "render cancelled: the client left");
        res.destroy();
        return null;
      }
      if (err instanceof RenderBusyError) {
        res.setHeader("Retry-After", "5");
        throw new HttpError(503, "busy", err.message);
      }
      if (err instanceof RenderError && err.code === "timeout")
        throw new HttpError(
          503,
          "render_timeout",
          `The image took longer than ${ctx.config.RENDER_TIMEOUT_SECONDS} s to render; ask for a smaller image or a lower sampling rate.`,
        );
      if (err instanceof RenderError && err.code === "unknown_dataset")
        throw new HttpError(404, "not_found", err.message);
      ctx.log.error({ err, dataset: params.dataset }, "server-side render failed");
      throw new HttpError(500, "render_failed", "The image could not be rendered; the failure has been logged.");
    } finally {
      res.off("close", onClose);
      release();
    }
  }

  const description =
    `At most ${RENDER_MAX_SAMPLING_RATE} samples per step and a budget of pixels (400 beyond them), a time budget ` +
    `per render (503), ${RENDER_PER_CLIENT} renders per client at once (429). Data sets made in code ` +
    "(`synthetic:`) need a session.";

  defineRoute(ctx, router, {
    method: "post",
    path: "/render",
    tag: "render",
    summary: "A PNG of RenderParams, rendered on the server (for browsers without WebGL2)",
    description,
    access: "public",
    body: RenderRequestSchema,
    responses: { 200: { binary: "image/png" } },
    errors: [401, 404, 429],
    etag: true,
    handler: ({ req, res, auth, body }) => answer(req, res, auth, body),
  });

  defineRoute(ctx, router, {
    method: "get",
    path: "/render",
    tag: "render",
    summary: "The same PNG for an <img src>: the RenderParams as base64url JSON in `params`",
    description,
    access: "public",
    query: RenderQuerySchema,
    responses: { 200: { binary: "image/png" } },
    errors: [401, 404, 429],
    etag: true,
    handler: ({ req, res, auth, query }) => {
      let params: unknown;
      try {
        params = JSON.parse(Buffer.from(query.params, "base64url").toString("utf8"));
      } catch {
        throw badRequest("query.params: must be base64url-encoded JSON", "invalid_params");
      }
      return answer(req, res, auth, { ...query, params });
    },
  });

  return router;
}
