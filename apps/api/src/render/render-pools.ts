// The API process's headless renderers, kept apart by who waits for them. The public pool draws /api/render for
// anyone (the study component's picture where a browser has no WebGL2): small, bounded per render by a time budget,
// its queue short. The quiz pool draws the figures and reference images of a running attempt. Each has its own
// Chromium, so no burst of anonymous renders ever stands between a student and a figure; the grader renders in a
// process of its own (grading/render-pool-renderer.ts). Both browsers start on first use and close when idle.
import { createRenderPool, loadCatalogueVolume, type RenderPool } from "@volumevisual/renderer/headless";

/** Renders that may wait for the public pool's page; more answer 503 busy at once. */
const PUBLIC_QUEUE = 6;

export function createPublicRenderPool(catalogueRoot: string, timeoutMs: number): RenderPool {
  return createRenderPool({
    pages: 1,
    maxQueue: PUBLIC_QUEUE,
    idleMs: 60_000,
    timeoutMs,
    resolveDataset: (id, variable) => loadCatalogueVolume(catalogueRoot, id, variable),
  });
}

export function createQuizImagePool(catalogueRoot: string): RenderPool {
  return createRenderPool({
    pages: 1,
    // The image store sends one render at a time (quiz/images/image-store.ts); a few more may wait.
    maxQueue: 8,
    idleMs: 60_000,
    resolveDataset: (id, variable) => loadCatalogueVolume(catalogueRoot, id, variable),
  });
}
