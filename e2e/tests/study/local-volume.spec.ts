// A student's own volume, opened in the browser (apps/web/src/study/local/): the NRRD fixture through the file
// picker, processed in Web Workers while the page never blocks for more than 50 ms, nothing uploaded, explored in
// both panels, and still in My volumes after a reload; a broken file says why and leaves the data set on screen.
import { readdirSync, readFileSync } from "node:fs";
import { resolve } from "node:path";
import type { Page, Request } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { DVR, IR, bothPanels, changedFraction, coverage, panel, studySpec, waitReady } from "./study-page.ts";

studySpec(["fuel"]);

const FIXTURES = resolve(import.meta.dirname, "../../fixtures");

/** Long tasks seen by a PerformanceObserver from the page's start (Chromium's "longtask" entries). */
async function watchLongTasks(page: Page) {
  await page.addInitScript(() => {
    const w = window as unknown as { __vvLongTasks: { start: number; duration: number }[] };
    w.__vvLongTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__vvLongTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: "longtask", buffered: true });
  });
}

/**
 * The longest long task between two of the page's performance marks, leaving out the tasks that drew a frame
 * ("vv:study:dvr-frame" / "vv:study:ir-frame" inside them): drawing is the renderer's work, which the bench times;
 * and the one that took the finished build ("vv:local:processed" inside it): that hand-over re-renders the panels
 * with the similarity map and representatives, as opening the volume does, after the workers are done.
 */
const longestTask = (page: Page, from: string, to: string) =>
  page.evaluate(
    ([a, b]) => {
      const at = (name: string) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
      const frames = performance
        .getEntriesByType("mark")
        .filter((m) => ["vv:study:dvr-frame", "vv:study:ir-frame", "vv:local:processed"].includes(m.name))
        .map((m) => m.startTime);
      const tasks = (window as unknown as { __vvLongTasks: { start: number; duration: number }[] }).__vvLongTasks;
      return tasks
        .filter((t) => t.start >= at(a!) && t.start <= at(b!))
        .filter((t) => !frames.some((f) => f >= t.start && f <= t.start + t.duration))
        .reduce((m, t) => Math.max(m, t.duration), 0);
    },
    [from, to],
  );

/** Every request the page makes with a body, so a test can say none carried the file. */
function watchUploads(page: Page): Request[] {
  const sent: Request[] = [];
  page.on("request", (r) => {
    if ((r.postDataBuffer()?.length ?? 0) > 0 || !["GET", "HEAD"].includes(r.method())) sent.push(r);
  });
  return sent;
}

test("a student opens an NRRD file: processed in workers, explored in both panels, kept in My volumes", async ({
  page,
}) => {
  await watchLongTasks(page);
  const uploads = watchUploads(page);
  await page.goto("/study/fuel");
  await waitReady(page);

  await expect(page.getByText(/nothing is uploaded\. Up to 256\.0 MiB of voxels/)).toBeVisible();
  // The similarity map's workers may start only once the volume is drawn (or after 20 s): the map can then never
  // be done before the first frame unless the page waits for it before opening the volume.
  await page.context().route(/similarity-task/, async (route) => {
    await page
      .waitForFunction(() => performance.getEntriesByName("vv:local:first-dvr-frame").length > 0, null, {
        timeout: 20_000,
      })
      .catch(() => undefined);
    await route.continue();
  });
  await page.getByLabel("Open your own volume").setInputFiles(resolve(FIXTURES, "local-volume.nrrd"));
  // The progress bars move; then the volume opens (seconds on a quiet machine, much longer on a busy one).
  await expect(page.getByRole("progressbar", { name: "Similarity map" })).toBeVisible();
  await expect(page).toHaveURL(/\/study\/local:[0-9a-f]{16}$/, { timeout: 120_000 });
  await waitReady(page);
  await expect(page.getByRole("group", { name: /Processing/ })).toHaveCount(0);

  // The bench's marks, each once, in this order: the volume is drawn as soon as it is parsed, before its similarity
  // map and representatives are done.
  const marks = await page.evaluate(() =>
    [
      "vv:local:dropped",
      "vv:local:opened",
      "vv:local:first-dvr-frame",
      "vv:local:similarity-done",
      "vv:local:processed",
    ].map((n) => ({
      n,
      count: performance.getEntriesByName(n).length,
      at: performance.getEntriesByName(n)[0]?.startTime,
    })),
  );
  expect(marks.map((m) => m.count)).toEqual([1, 1, 1, 1, 1]);
  const order = [...marks].sort((a, b) => a.at! - b.at!).map((m) => m.n);
  expect(order).toEqual(marks.map((m) => m.n));
  // The main thread never blocked for long while the workers read, parsed and processed the file: before the volume
  // opened, and after its first frame while the similarity map and meshes were built. (Opening it, the panels'
  // re-render, GPU upload and first frame, is the renderer's work and is timed by the bench.)
  const longest = Math.max(
    await longestTask(page, "vv:local:dropped", "vv:local:opened"),
    await longestTask(page, "vv:local:first-dvr-frame", "vv:local:processed"),
  );
  const timeline = await page.evaluate(() => {
    const at = (n: string) => performance.getEntriesByName(n)[0]?.startTime ?? 0;
    const t0 = at("vv:local:dropped");
    const marks = ["opened", "first-dvr-frame", "similarity-done", "processed"].map(
      (n) => `${n} ${Math.round(at(`vv:local:${n}`) - t0)}`,
    );
    const tasks = (window as unknown as { __vvLongTasks: { start: number; duration: number }[] }).__vvLongTasks
      .filter((t) => t.start >= t0)
      .map((t) => `${Math.round(t.start - t0)}+${Math.round(t.duration)}`);
    return `marks (ms after the drop): ${marks.join(", ")}; long tasks: ${tasks.join(" ")}`;
  });
  console.log(`local-volume: longest main-thread task while processing ${longest} ms; ${timeline}`);
  expect(longest).toBeLessThanOrEqual(50);

  expect(uploads.map((r) => `${r.method()} ${r.url()}`)).toEqual([]);

  // Both panels draw it; the isovalue slider walks the representatives and changes the isosurface only.
  const before = await bothPanels(page);
  expect(coverage(before.dvr)).toBeGreaterThan(1000);
  expect(coverage(before.ir)).toBeGreaterThan(1000);
  const iso = page.getByRole("slider", { name: "Isovalue", exact: true });
  const first = await iso.getAttribute("aria-valuetext");
  expect(first).toMatch(/, representative \d of \d$/);
  await iso.press("ArrowRight");
  await expect(iso).not.toHaveAttribute("aria-valuetext", first!);
  await waitReady(page);
  const after = await bothPanels(page);
  expect(changedFraction(before.ir, after.ir)).toBeGreaterThan(0.002);
  expect(changedFraction(before.dvr, after.dvr)).toBe(0);

  // After a reload the address opens it again from IndexedDB, and My volumes lists it.
  const url = page.url();
  await page.reload();
  await waitReady(page);
  expect(page.url()).toBe(url);
  const id = new URL(url).pathname.split("/").pop()!;
  const entry = page.getByRole("region", { name: "My volumes" }).locator(`li[data-id="${id}"]`);
  await expect(entry).toContainText("local-volume.nrrd");
  await expect(entry).toContainText("48×48×48 uint8");
  await expect(panel(page, DVR).getByRole("button", { name: "Save image" })).toBeEnabled();
  expect(coverage((await bothPanels(page)).ir)).toBeGreaterThan(1000);

  // Removed, its address says it is not on this browser.
  await entry.getByRole("button", { name: "Remove local-volume.nrrd" }).click();
  await expect(entry).toHaveCount(0);
  await page.goto(url);
  await expect(panel(page, DVR).getByText(/This volume is not in My volumes on this browser/)).toBeVisible();
  await expect(panel(page, IR).getByText(/This volume is not in My volumes on this browser/)).toBeVisible();
});

test("a student opens a DICOM series (its folder's files): slices in order, drawn in both panels", async ({ page }) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  const folder = resolve(FIXTURES, "dicom-series");
  const files = readdirSync(folder)
    .sort()
    .reverse()
    .map((f) => resolve(folder, f));
  await page.getByLabel("Open your own volume").setInputFiles(files);
  await expect(page).toHaveURL(/\/study\/local:[0-9a-f]{16}$/, { timeout: 120_000 });
  await waitReady(page);
  const id = new URL(page.url()).pathname.split("/").pop()!;
  const entry = page.getByRole("region", { name: "My volumes" }).locator(`li[data-id="${id}"]`);
  await expect(entry).toContainText("32×32×12");
  const { dvr, ir } = await bothPanels(page);
  expect(coverage(dvr)).toBeGreaterThan(1000);
  expect(coverage(ir)).toBeGreaterThan(1000);
  // The slices' spacing comes from the headers: 0.8 mm in-plane, 2.5 mm between slices.
  await expect(page.getByText("32 × 32 × 12 samples, spacing 0.8 × 0.8 × 2.5 mm")).toBeVisible();
});

test("a student drops a broken file and reads why; the data set on screen stays", async ({ page }) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  // A synthetic drop anywhere on the workspace, with the file in a DataTransfer.
  const bytes = readFileSync(resolve(FIXTURES, "broken-truncated.nrrd"));
  await page.evaluate((b64) => {
    const data = new DataTransfer();
    data.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], "broken-truncated.nrrd"));
    const target = document.querySelector(".vv-workspace")!;
    target.dispatchEvent(new DragEvent("dragenter", { dataTransfer: data, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
  }, bytes.toString("base64"));
  const alert = page.getByRole("region", { name: "Your own volume" }).getByRole("alert");
  await expect(alert).toContainText("broken-truncated.nrrd could not be opened: NRRD:");
  await expect(alert).toContainText("(truncated)");
  await expect(page).toHaveURL(/\/study\/fuel$/);
  await expect(page.locator(".vv-study")).toHaveAttribute("data-status", "ready");
  await alert.getByRole("button", { name: "Dismiss" }).click();
  await expect(alert).toHaveCount(0);
});
