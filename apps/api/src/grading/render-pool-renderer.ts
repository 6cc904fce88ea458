// The grader's renderer: a headless render pool (one long-lived Chromium with one page, reused across jobs; the
// page keeps the last volume uploaded, so a batch on one data set uploads it once), rendering without jitter.
import type { RenderMode } from "@volumevisual/quiz-schema";
import { createRenderPool, type RenderPool } from "@volumevisual/renderer/headless";
import { catalogueRoot } from "../datasets/catalogue-root.ts";
import { datasetResolver } from "../render/render-pools.ts";
import type { GradingRenderer } from "./grade-answer.ts";

export interface PoolRenderer extends GradingRenderer {
  readonly pool: RenderPool;
  close(): Promise<void>;
}

export function createGradingRenderer(options: {
  size: number;
  timeoutMs: number;
  datasetsRoot?: string | undefined;
  /** Volumes shared to courses (course-volumes/); the worker checks the attempt's course before it renders one. */
  courseVolumesRoot?: string | undefined;
}): PoolRenderer {
  const root = catalogueRoot(options.datasetsRoot);
  const pool = createRenderPool({
    pages: 1,
    maxQueue: 4,
    // A worker stays ready between bursts of submissions; an idle browser is closed after a while.
    idleMs: 10 * 60_000,
    width: options.size,
    height: options.size,
    timeoutMs: options.timeoutMs,
    resolveDataset: datasetResolver(root, options.courseVolumesRoot),
  });
  return {
    pool,
    async render(params, mode: RenderMode, size) {
      const source = params.dataset.variable
        ? { datasetId: params.dataset.id, variable: params.dataset.variable }
        : { datasetId: params.dataset.id };
      const [panel] = await pool.renderImages(params, source, mode, { width: size, height: size });
      if (!panel) throw new Error("the renderer returned no image");
      return panel;
    },
    close: () => pool.close(),
  };
}
