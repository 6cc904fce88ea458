// Driving the study component as a person would: open a data set (past the tour, unless a test is about it),
// wait until every panel shows the current state (data-status="ready"), and read a panel's pixels through its own
// "Save image" button (the PNG a student would download), decoded in the page.
import { readFileSync } from "node:fs";
import type { APIRequestContext, Locator, Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";

export const DVR = "Direct volume rendering";
export const IR = "Isosurface rendering";

export interface Pixels {
  width: number;
  height: number;
  data: Uint8Array;
  /** The PNG as downloaded. */
  png: Buffer;
}

/** The derived outputs (histogram, similarity map, meshes) built before a test needs them, so timing never varies. */
export async function prepareDatasets(request: APIRequestContext, ids: string[]): Promise<void> {
  for (const id of ids) {
    const view = (await (await request.get(`/api/datasets/${id}`)).json()) as {
      variables: { urls: { similarity: string } }[];
    };
    for (const v of view.variables) {
      await expect
        .poll(async () => (await request.get(v.urls.similarity)).status(), { timeout: 120_000, intervals: [500] })
        .toBe(200);
    }
  }
}

export async function skipTour(page: Page): Promise<void> {
  await page.addInitScript(() => localStorage.setItem("vv.tour.v1", "done"));
}

/**
 * The setting of a spec about the workspace: half-resolution panels (SwiftShader casts a quarter of the rays, and
 * every comparison still has thousands of pixels), these data sets built before the first test, the tour seen.
 */
export function studySpec(datasets: string[]): void {
  test.use({ viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 });
  test.beforeAll(async ({ request }) => prepareDatasets(request, datasets));
  test.beforeEach(async ({ page }) => skipTour(page));
}

export const study = (page: Page) => page.locator(".vv-study");

export async function waitReady(page: Page): Promise<void> {
  await expect(study(page)).toHaveAttribute("data-status", "ready", { timeout: 60_000 });
}

export async function openStudy(page: Page, path: string): Promise<void> {
  await page.goto(path);
  await waitReady(page);
}

export const panel = (page: Page, title: string): Locator => page.getByRole("region", { name: title, exact: true });

export async function panelPixels(page: Page, title: string): Promise<Pixels> {
  const downloaded = page.waitForEvent("download");
  await panel(page, title).getByRole("button", { name: "Save image" }).click();
  const download = await downloaded;
  const png = readFileSync(await download.path());
  const decoded = await page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext("2d")!;
    ctx.drawImage(bitmap, 0, 0);
    const data = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    let s = "";
    for (let i = 0; i < data.length; i += 0x8000) s += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { width: bitmap.width, height: bitmap.height, data: btoa(s) };
  }, png.toString("base64"));
  return {
    width: decoded.width,
    height: decoded.height,
    data: new Uint8Array(Buffer.from(decoded.data, "base64")),
    png,
  };
}

export async function bothPanels(page: Page): Promise<{ dvr: Pixels; ir: Pixels }> {
  return { dvr: await panelPixels(page, DVR), ir: await panelPixels(page, IR) };
}

/** Share of pixels that differ by more than `tolerance` in some channel. */
export function changedFraction(a: Pixels, b: Pixels, tolerance = 2): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let changed = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (
      Math.abs(a.data[i]! - b.data[i]!) > tolerance ||
      Math.abs(a.data[i + 1]! - b.data[i + 1]!) > tolerance ||
      Math.abs(a.data[i + 2]! - b.data[i + 2]!) > tolerance
    )
      changed++;
  }
  return changed / (a.width * a.height);
}

/** Pixels that are not the background (the panel's top-left pixel, which the volume never reaches at the defaults). */
export function coverage(img: Pixels, background: readonly [number, number, number] = [255, 255, 255]): number {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (
      Math.abs(img.data[i]! - background[0]) > 6 ||
      Math.abs(img.data[i + 1]! - background[1]) > 6 ||
      Math.abs(img.data[i + 2]! - background[2]) > 6
    )
      n++;
  }
  return n;
}

export const samePixels = (a: Pixels, b: Pixels) => Buffer.from(a.data).equals(Buffer.from(b.data));
