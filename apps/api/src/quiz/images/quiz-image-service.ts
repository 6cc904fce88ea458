// The API process's one quiz image store (image-store.ts) and its headless renderer (render/render-pools.ts
// createQuizImagePool), shared by the image routes (routes/quiz-images.ts) and by what renders ahead: every image a
// quiz can show, at the sizes of QUIZ_IMAGES_AHEAD, when the quiz is installed (the sync at start, server.ts) or a
// course quiz is published (routes/authoring-quizzes.ts). A student who comes first still gets the image: their
// request goes before the images rendered ahead, and shares the render if it has begun.
import { resolve } from "node:path";
import type { RenderPool } from "@volumevisual/renderer/headless";
import type { AppContext } from "../../context.ts";
import { catalogueRoot } from "../../datasets/catalogue-root.ts";
import { repoRoot } from "../../db/migrations.ts";
import { courseVolumesRoot } from "../../course-volumes/service.ts";
import { createQuizImagePool } from "../../render/render-pools.ts";
import { quizVersion } from "../quiz-store.ts";
import { everyQuizImage } from "./image-spec.ts";
import { createQuizImageStore, type PrepareResult, type QuizImageStore } from "./image-store.ts";

export function quizImageDir(ctx: AppContext): string {
  return resolve(repoRoot, ctx.config.DATA_DIR, "quiz-images");
}

interface Service {
  store: QuizImageStore;
  stopped: boolean;
}

const services = new WeakMap<AppContext, Service>();

function serviceOf(
  ctx: AppContext,
  given?: { store?: QuizImageStore | undefined; pool?: RenderPool | undefined },
): Service {
  const known = services.get(ctx);
  if (known) return known;
  let pool = given?.pool ?? null;
  const quizPool = () => {
    if (!pool) {
      const made = createQuizImagePool(catalogueRoot(ctx.config.DATASETS_ROOT), courseVolumesRoot(ctx.config));
      ctx.onClose(() => made.close());
      pool = made;
    }
    return pool;
  };
  const store =
    given?.store ??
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
  const service: Service = { store, stopped: false };
  ctx.onClose(() => {
    service.stopped = true;
    store.close();
  });
  services.set(ctx, service);
  return service;
}

/** The process's quiz image store; `given` replaces its parts, for tests (only on the first call of a context). */
export function quizImageStore(
  ctx: AppContext,
  given?: { store?: QuizImageStore | undefined; pool?: RenderPool | undefined },
): QuizImageStore {
  return serviceOf(ctx, given).store;
}

/**
 * Renders every image of one quiz version that is not on disk yet, behind any person's request, and logs what it
 * did ("quiz images prepared"). Null when QUIZ_IMAGES_AHEAD is off or the server is stopping.
 */
export async function prepareQuizVersionImages(
  ctx: AppContext,
  quizVersionId: string,
  why: "installed" | "published",
): Promise<PrepareResult | null> {
  const sizes = ctx.config.quizImagesAhead;
  const service = serviceOf(ctx);
  if (sizes.length === 0 || service.stopped) return null;
  const started = Date.now();
  const { quiz } = await quizVersion(ctx.db(), quizVersionId);
  const requests = everyQuizImage(quiz).flatMap(({ questionId, spec }) =>
    sizes.map((size) => ({ quizVersionId, questionId, spec, size })),
  );
  const result = await service.store.prepare(requests);
  if (!service.stopped)
    ctx.log.info(
      { quiz: quiz.id, quizVersion: quizVersionId, why, images: requests.length, ...result, ms: Date.now() - started },
      "quiz images prepared",
    );
  return result;
}

/**
 * What runs after the sync at start: the images of every installed quiz file's current version, one after another.
 * A course's quizzes were rendered when they were published; one whose images were lost with DATA_DIR renders each
 * image on its first request, as any image does.
 */
export async function prepareInstalledQuizImages(ctx: AppContext): Promise<void> {
  if (ctx.config.quizImagesAhead.length === 0) return;
  const rows = await ctx.db().$queryRaw<{ id: string }[]>`
    SELECT v.id FROM "Quiz" q JOIN "QuizVersion" v ON v."quizId" = q.id AND v."contentHash" = q."currentHash"
    WHERE q."archivedAt" IS NULL AND q."courseId" IS NULL ORDER BY q.id`;
  for (const { id } of rows) {
    if (serviceOf(ctx).stopped) return;
    await prepareQuizVersionImages(ctx, id, "installed");
  }
}

/** Starts work that no request waits for, logging a failure instead of letting it go unseen. */
export function inBackground(ctx: AppContext, what: string, work: () => Promise<unknown>): void {
  void work().catch((err: unknown) => {
    if (!serviceOf(ctx).stopped) ctx.log.error({ err }, `${what} failed`);
  });
}
