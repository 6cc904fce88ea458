// The API process's headless renderers, kept apart by who waits for them. The public pool draws /api/render for
// anyone (the study component's picture where a browser has no WebGL2): small, bounded per render by a time budget,
// its queue short. The quiz pool draws the figures and reference images of a running attempt. Each has its own
// Chromium, so no burst of anonymous renders ever stands between a student and a figure; the grader renders in a
// process of its own (grading/render-pool-renderer.ts). Both browsers start on first use and close when idle.
import { isCourseVolumeId } from "@volumevisual/quiz-schema";
import { createRenderPool, loadCatalogueVolume, type RenderPool } from "@volumevisual/renderer/headless";
import type { Volume } from "@volumevisual/volume";

/** Renders that may wait for the public pool's page; more answer 503 busy at once. */
const PUBLIC_QUEUE = 6;

/**
 * Data sets by id: the catalogue's, and volumes shared to courses ("course-" ids) from their own catalogue root
 * (course-volumes/service.ts). Whether the caller may render a course's volume is checked before it asks: by
 * routes/render.ts for the session's course, by the grader for the attempt's.
 */
export function datasetResolver(
  catalogueRoot: string,
  courseVolumesRoot?: string,
): (id: string, variable?: string) => Promise<Volume> {
  return (id, variable) =>
    loadCatalogueVolume(courseVolumesRoot && isCourseVolumeId(id) ? courseVolumesRoot : catalogueRoot, id, variable);
}

export function createPublicRenderPool(
  catalogueRoot: string,
  timeoutMs: number,
  courseVolumesRoot?: string,
): RenderPool {
  return createRenderPool({
    pages: 1,
    maxQueue: PUBLIC_QUEUE,
    idleMs: 60_000,
    timeoutMs,
    resolveDataset: datasetResolver(catalogueRoot, courseVolumesRoot),
  });
}

export function createQuizImagePool(catalogueRoot: string, courseVolumesRoot?: string): RenderPool {
  return createRenderPool({
    pages: 1,
    // The image store sends one render at a time (quiz/images/image-store.ts); a few more may wait.
    maxQueue: 8,
    idleMs: 60_000,
    resolveDataset: datasetResolver(catalogueRoot, courseVolumesRoot),
  });
}
