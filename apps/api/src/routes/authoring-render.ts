// The reference image of a drafted parameter task as students will see it, for the authoring editor:
//   POST /api/authoring/render  { params, mode, size }  -> image/png
// Instructors only. Rendered by the headless renderer in a quiz image pool of this router's own
// (render/render-pools.ts createQuizImagePool: never behind anyone's /api/render, and an author's edits never make a
// student's reference image wait), one at a time and cached in memory by content hash (render/draft-renders.ts).
// The hash is the quiz images' own (quiz/images/image-spec.ts), so the ETag names exactly the pixels a student gets.
import { DraftRenderRequestSchema, type RenderParams } from "@volumevisual/quiz-schema";
import { RenderBusyError, RenderError, type RenderPool } from "@volumevisual/renderer/headless";
import { Router } from "express";
import type { AppContext } from "../context.ts";
import { catalogueRoot } from "../datasets/catalogue-root.ts";
import { defineRoute } from "../http/api-route.ts";
import { HttpError } from "../http/errors.ts";
import { createDraftRenders, DraftRendersBusyError } from "../render/draft-renders.ts";
import { courseVolumesRoot } from "../course-volumes/service.ts";
import { createQuizImagePool } from "../render/render-pools.ts";

const sourceOf = (params: RenderParams) =>
  params.dataset.variable
    ? { datasetId: params.dataset.id, variable: params.dataset.variable }
    : { datasetId: params.dataset.id };

export function authoringRenderRoutes(ctx: AppContext, given?: RenderPool): Router {
  const router = Router();
  let pool = given ?? null;
  const authoringPool = () => {
    if (!pool) {
      const made = createQuizImagePool(catalogueRoot(ctx.config.DATASETS_ROOT), courseVolumesRoot(ctx.config));
      ctx.onClose(() => made.close());
      pool = made;
    }
    return pool;
  };
  const renders = createDraftRenders({
    render: async (params, mode, size) => {
      const started = Date.now();
      const png = await authoringPool().render(params, sourceOf(params), mode, { width: size, height: size });
      ctx.log.info({ dataset: params.dataset.id, mode, size, ms: Date.now() - started }, "draft image rendered");
      return png;
    },
  });

  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/render",
    tag: "authoring",
    summary: "A drafted question's reference image as students will see it (PNG)",
    description:
      "Rendered on the server by the headless renderer at 256 or 512 px, one at a time; identical requests are " +
      "answered from a bounded cache and by ETag. 503 with Retry-After while too many renders wait.",
    access: ["instructor"],
    body: DraftRenderRequestSchema,
    responses: { 200: { binary: "image/png" } },
    errors: [400, 404, 500, 503],
    etag: true,
    handler: async ({ req, res, body }) => {
      const done = { status: 200 as const, body: undefined };
      const request = { params: body.params, mode: body.mode, size: body.size };
      const etag = `"${renders.hashOf(request)}"`;
      res.setHeader("ETag", etag);
      res.setHeader("Cache-Control", "private, no-cache");
      if (req.get("if-none-match") === etag) {
        res.status(304).end();
        return done;
      }
      const gone = new AbortController();
      const onClose = () => {
        if (!res.writableEnded) gone.abort();
      };
      res.on("close", onClose);
      try {
        const image = await renders.get(request, gone.signal);
        res.status(200).type("image/png").send(image.png);
        return done;
      } catch (err) {
        if (gone.signal.aborted) {
          res.destroy();
          return done;
        }
        if (err instanceof DraftRendersBusyError || err instanceof RenderBusyError) {
          res.setHeader("Retry-After", "3");
          throw new HttpError(503, "busy", err.message);
        }
        if (err instanceof RenderError && err.code === "unknown_dataset")
          throw new HttpError(404, "not_found", err.message);
        ctx.log.error({ err, dataset: body.params.dataset }, "a draft image could not be rendered");
        throw new HttpError(500, "render_failed", "The image could not be rendered; the failure has been logged.");
      } finally {
        res.off("close", onClose);
      }
    },
  });

  return router;
}
