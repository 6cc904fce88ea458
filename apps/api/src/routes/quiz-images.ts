// Reference images and figures of quiz questions, as PNG for <img src>:
//   GET /api/attempts/:attemptId/questions/:questionId/reference.png?size=512
//   GET /api/attempts/:attemptId/questions/:questionId/figures/:figureId.png?size=512
// For the attempt's student and the course's staff; the question comes from the attempt's own quiz version, so an
// edited quiz never changes the images of a running attempt. Rendered on the server from the parameters the
// student never receives, in the quiz pool (render/render-pools.ts: never behind anyone's /api/render), kept on disk
// (quiz/images/image-store.ts), mostly before anyone asks (quiz/images/quiz-image-service.ts renders a quiz's
// images when it is installed or published), and answered with a content ETag (304 on a repeat).
// `X-Quiz-Image-Cache` says whether the image was on disk (`hit`) or the request waited for its render (`miss`).
import { FigureIdSchema, QuestionIdSchema } from "@volumevisual/quiz-schema";
import type { RenderPool } from "@volumevisual/renderer/headless";
import { Router, type Request, type Response } from "express";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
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
import type { QuizImageStore } from "../quiz/images/image-store.ts";
import { quizImageStore } from "../quiz/images/quiz-image-service.ts";
import { quizVersion } from "../quiz/quiz-store.ts";

export { quizImageDir } from "../quiz/images/quiz-image-service.ts";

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

export function quizImageRoutes(ctx: AppContext, store?: QuizImageStore, given?: RenderPool): Router {
  const router = Router();
  const images = quizImageStore(ctx, { store, pool: given });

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
    let image: Awaited<ReturnType<QuizImageStore["get"]>>;
    try {
      image = await images.get(request);
    } catch (err) {
      ctx.log.error({ err, question: p.questionId, image: name }, "a quiz image could not be rendered");
      throw new HttpError(500, "render_failed", "The image could not be rendered; the failure has been logged.");
    }
    res.setHeader("X-Quiz-Image-Cache", image.cache);
    res.status(200).type("image/png").send(image.png);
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
