// Reference images and figures of quiz questions, as PNG for <img src>:
//   GET /api/attempts/:attemptId/questions/:questionId/reference.png?size=512
//   GET /api/attempts/:attemptId/questions/:questionId/figures/:figureId.png?size=512
// For the attempt's student and the course's staff; the question comes from the attempt's own quiz version, so an
// edited quiz never changes the images of a running attempt. Rendered once on the server from the parameters the
// student never receives, in the quiz pool (render/render-pools.ts: never behind anyone's /api/render), kept on disk
// (quiz/images/image-store.ts) and answered with a content ETag (304 on a repeat).
import { resolve } from "node:path";
import { FigureIdSchema, QuestionIdSchema } from "@volumevisual/quiz-schema";
import type { RenderPool } from "@volumevisual/renderer/headless";
import { Router, type Request, type Response } from "express";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { catalogueRoot } from "../datasets/catalogue-root.ts";
import { repoRoot } from "../db/migrations.ts";
import { defineRoute } from "../http/api-route.ts";
import { HttpError, notFound } from "../http/errors.ts";
import { attemptFor } from "../quiz/access.ts";
import { attemptQuestion } from "../quiz/attempt-questions.ts";
import {
  DEFAULT_QUIZ_IMAGE_SIZE,
  QUIZ_IMAGE_SIZES,
  findQuestionImage,
  type QuizImageName,
  type QuizImageSize,
} from "../quiz/images/image-spec.ts";
import { createQuizImageStore, type QuizImageStore } from "../quiz/images/image-store.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { createQuizImagePool } from "../render/render-pools.ts";

const ALL = ["student", "ta", "instructor"] as const;
const ImageParams = z.object({ attemptId: z.uuid(), questionId: QuestionIdSchema });
const FigureParams = ImageParams.extend({ figureId: FigureIdSchema });
const ImageQuery = z.object({
  size: z.coerce
    .number()
    .refine((n): n is QuizImageSize => (QUIZ_IMAGE_SIZES as readonly number[]).includes(n), {
      message: `must be one of ${QUIZ_IMAGE_SIZES.join(", ")}`,
    })
    .default(DEFAULT_QUIZ_IMAGE_SIZE),
});

export function quizImageDir(ctx: AppContext): string {
  return resolve(repoRoot, ctx.config.DATA_DIR, "quiz-images");
}

export function quizImageRoutes(ctx: AppContext, store?: QuizImageStore, given?: RenderPool): Router {
  const router = Router();
  let pool = given ?? null;
  const quizPool = () => {
    if (!pool) {
      const made = createQuizImagePool(catalogueRoot(ctx.config.DATASETS_ROOT));
      ctx.onClose(() => made.close());
      pool = made;
    }
    return pool;
  };
  const images =
    store ??
    createQuizImageStore({
      dir: quizImageDir(ctx),
      log: ctx.log,
      render: (params, mode, size) => {
        const source = params.dataset.variable
          ? { datasetId: params.dataset.id, variable: params.dataset.variable }
          : { datasetId: params.dataset.id };
        return quizPool().render(params, source, mode, size);
      },
    });

  async function answer(
    req: Request,
    res: Response,
    auth: Auth,
    p: z.output<typeof ImageParams>,
    size: QuizImageSize,
    name: QuizImageName,
  ) {
    const attempt = await attemptFor(ctx.db(), auth, p.attemptId);
    const { questions } = await quizVersion(ctx.db(), attempt.quizVersionId);
    // The attempt's variant: its reference renders from the variant's parameters, and since those are part of the
    // image's content hash (image-spec.ts imageHash), each variant has its own file and ETag.
    const question = attemptQuestion(questions, p.questionId, attempt.seed);
    if (!question) throw notFound(`This quiz has no question "${p.questionId}".`);
    const spec = findQuestionImage(question, name);
    if (!spec)
      throw notFound(
        name === "reference"
          ? `Question ${p.questionId} has no reference image.`
          : `Question ${p.questionId} has no figure "${name.slice("figure:".length)}".`,
      );
    const request = { quizVersionId: attempt.quizVersionId, questionId: p.questionId, spec, size };
    const etag = `"${images.hashOf(request)}"`;
    res.setHeader("ETag", etag);
    // Private: only the attempt's student and staff may see it. The content behind a URL only changes with the
    // renderer's revision, so a day is safe and revalidation is one cheap 304.
    res.setHeader("Cache-Control", "private, max-age=86400");
    if (req.get("if-none-match") === etag) {
      res.status(304).end();
      return { status: 200 as const, body: undefined };
    }
    let png: Buffer;
    try {
      png = (await images.get(request)).png;
    } catch (err) {
      ctx.log.error({ err, question: p.questionId, image: name }, "a quiz image could not be rendered");
      throw new HttpError(500, "render_failed", "The image could not be rendered; the failure has been logged.");
    }
    res.status(200).type("image/png").send(png);
    return { status: 200 as const, body: undefined };
  }

  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/questions/:questionId/reference.png",
    tag: "attempts",
    summary: "A parameter task's reference image, rendered from parameters the student never receives",
    access: ALL,
    params: ImageParams,
    query: ImageQuery,
    responses: { 200: { binary: "image/png" } },
    errors: [404, 500],
    etag: true,
    handler: ({ req, res, auth, params, query }) => answer(req, res, auth, params, query.size, "reference"),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/attempts/:attemptId/questions/:questionId/figures/:figureId.png",
    tag: "attempts",
    summary: "A figure of a question, rendered from the author's parameters",
    access: ALL,
    params: FigureParams,
    query: ImageQuery,
    responses: { 200: { binary: "image/png" } },
    errors: [404, 500],
    etag: true,
    handler: ({ req, res, auth, params, query }) =>
      answer(req, res, auth, params, query.size, `figure:${params.figureId}`),
  });
  return router;
}
