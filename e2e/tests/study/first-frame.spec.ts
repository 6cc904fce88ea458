// What opening /study/<id> does before its first DVR frame (data/early-fetch.ts, layout/stage.ts): the catalogue
// and the volume are asked for once each, from the app's entry; one WebGL context is made for the page; the
// isosurface is drawn in a frame after the first DVR frame, not in it.
import { expect, test } from "../../fixtures.ts";
import { studySpec, waitReady } from "./study-page.ts";

studySpec(["fuel"]);

test("opening a data set fetches its catalogue and volume once, early, and makes one WebGL context", async ({
  page,
}) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  await page.waitForFunction(() => performance.getEntriesByName("vv:study:ir-frame", "mark").length > 0);
  const seen = await page.evaluate(() => {
    const marks = (name: string) =>
      performance
        .getEntriesByName(name, "mark")
        .map((m) => ({ at: m.startTime, detail: (m as PerformanceMark).detail as Record<string, unknown> }));
    const requests = (performance.getEntriesByType("resource") as PerformanceResourceTiming[]).map(
      (e) => new URL(e.name).pathname,
    );
    return {
      catalogueRequests: requests.filter((p) => p === "/api/datasets").length,
      volumeRequests: requests.filter((p) => p === "/api/datasets/fuel/variables/value/volume").length,
      catalogue: marks("vv:study:catalogue"),
      volume: marks("vv:study:volume-bytes"),
      viewers: marks("vv:study:viewer-ready").length,
      dvr: marks("vv:study:dvr-frame"),
      ir: marks("vv:study:ir-frame"),
    };
  });
  expect(seen.catalogueRequests).toBe(1);
  expect(seen.volumeRequests).toBe(1);
  // Both came from the early requests (main.tsx, before the study page's code loaded).
  expect(seen.catalogue.map((m) => m.detail["early"])).toEqual([true]);
  expect(seen.volume.map((m) => m.detail["early"])).toEqual([true]);
  // Re-rendering the page must not make a new context (each one compiles and uploads everything again).
  expect(seen.viewers).toBe(1);
  expect(seen.dvr).toHaveLength(1);
  expect(seen.dvr[0]!.detail["dataset"]).toBe("fuel");
  expect(seen.ir).toHaveLength(1);
  expect(seen.ir[0]!.at).toBeGreaterThan(seen.dvr[0]!.at);
});
