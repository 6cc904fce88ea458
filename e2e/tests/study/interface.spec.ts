// The parts of the interface a newcomer meets. The tour (skippable, remembered,
// started again from Help), every control named by its visible label, Save image, phones with stacked panels
// and touch, and every data set of the study set opening in both panels without a console error.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import {
  DVR,
  IR,
  bothPanels,
  changedFraction,
  coverage,
  openStudy,
  panel,
  panelPixels,
  prepareDatasets,
  skipTour,
  waitReady,
} from "./study-page.ts";

test.use({ viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 });

async function studySet(page: Page): Promise<string[]> {
  const res = await page.request.get("/api/datasets");
  const body = (await res.json()) as { datasets: { id: string; set: string }[] };
  return body.datasets.filter((d) => d.set === "study").map((d) => d.id);
}

test("the tour walks through every part, is remembered once skipped, and Help starts it again", async ({ page }) => {
  await prepareDatasets(page.request, ["fuel"]);
  await page.goto("/study/fuel");
  const tour = page.getByRole("dialog");
  await expect(tour).toContainText("Welcome to VolumeVisual");
  const count = tour.locator(".vv-tour__count");
  const total = Number((await count.textContent())!.match(/of (\d+)/)![1]);
  expect(total).toBeGreaterThanOrEqual(8);
  // Each step names a part that is on the page (its spotlight around it), the folded groups unfolding as it goes.
  for (let step = 1; step < total; step++) {
    await tour.getByRole("button", { name: "Next" }).click();
    await expect(count).toHaveText(`Step ${step + 1} of ${total}`);
  }
  await expect(page.getByRole("button", { name: "Lighting Parameters" })).toHaveAttribute("aria-expanded", "true");
  await tour.getByRole("button", { name: "Back" }).click();
  await expect(count).toHaveText(`Step ${total - 1} of ${total}`);
  await tour.press("Escape");
  await expect(tour).toHaveCount(0);

  await page.reload();
  await waitReady(page);
  await expect(page.getByRole("dialog")).toHaveCount(0);
  await page.getByRole("button", { name: "Help", exact: true }).click();
  await expect(page.getByRole("dialog")).toContainText("Welcome to VolumeVisual");
  await page.getByRole("button", { name: "Skip tour" }).click();
  await expect(page.getByRole("dialog")).toHaveCount(0);
});

test("every control's accessible name is its visible label, and every group is there", async ({ page }) => {
  await skipTour(page);
  await prepareDatasets(page.request, ["fuel"]);
  await openStudy(page, "/study/fuel");
  for (const group of [
    "Cutting Plane",
    "Lighting Parameters",
    "Viewing Parameters",
    "Volume Rendering",
    "Isosurface Rendering",
  ]) {
    const button = page.getByRole("button", { name: group, exact: true });
    if ((await button.getAttribute("aria-expanded")) !== "true") await button.click();
    await expect(button).toHaveAttribute("aria-expanded", "true");
  }
  const controls = page.locator(".vv-workspace__controls");
  const labels = await controls.locator("label[for]").evaluateAll((els) =>
    els.map((el) => ({
      // A switch's label also shows its state ("On"), hidden from screen readers: its name is the label part.
      text: (el.querySelector(".vv-switch__label") ?? el).textContent.trim(),
      for: el.getAttribute("for")!,
    })),
  );
  const names = labels.map((l) => l.text);
  for (const expected of [
    "X min",
    "X max",
    "Y min",
    "Y max",
    "Z min",
    "Z max",
    "Ambient",
    "Diffuse",
    "Specular",
    "Shininess",
    "Contrast",
    "Translate X",
    "Translate Y",
    "Scale",
    "Sampling Rate",
    "Isovalue",
  ])
    expect(names).toContain(expected);
  for (const label of labels) {
    // The control found by that name is the very one the label is for, and it shows a value.
    const control = controls.locator(`[id="${label.for}"]`);
    await expect(control).toHaveAccessibleName(label.text);
    if ((await control.getAttribute("type")) === "range") {
      await expect(controls.getByRole("slider", { name: label.text, exact: true })).toHaveAttribute("id", label.for);
      await expect(control).toHaveAttribute("aria-valuetext", /\S/);
    }
  }
  await expect(controls.getByRole("switch", { name: "Lighting", exact: true })).toBeVisible();
  await expect(controls.getByRole("switch", { name: "Axes", exact: true })).toBeVisible();
  await expect(controls.getByRole("link", { name: "About" })).toHaveAttribute("href", "/about");
  await expect(controls.getByRole("button", { name: "Reset All" })).toBeEnabled();
  // The data set's description and credit.
  await expect(controls).toContainText("Credit");
});

test("Save image downloads a PNG of either panel, named for the data set and technique", async ({ page }) => {
  await skipTour(page);
  await prepareDatasets(page.request, ["fuel"]);
  await openStudy(page, "/study/fuel");
  const view = await panel(page, IR).getByRole("group", { name: "Isosurface rendering view" }).boundingBox();
  const downloaded = page.waitForEvent("download");
  await panel(page, IR).getByRole("button", { name: "Save image" }).click();
  const download = await downloaded;
  expect(download.suggestedFilename()).toBe("fuel-ir.png");
  const ir = await panelPixels(page, IR);
  expect(ir.png.subarray(1, 4).toString("latin1")).toBe("PNG");
  // The canvas' pixels at the device pixel ratio (0.5 here): the view's CSS size, halved.
  expect(Math.abs(ir.width - view!.width * 0.5)).toBeLessThanOrEqual(1);
  expect(coverage(ir)).toBeGreaterThan(500);
  await expect(panel(page, IR).getByRole("status").filter({ hasText: "Saved fuel-ir.png" })).toBeVisible();
});

test.describe("on a phone", () => {
  test.use({ viewport: { width: 390, height: 800 }, deviceScaleFactor: 0.5, hasTouch: true, isMobile: true });

  test("the panels stack and a one-finger drag turns both", async ({ page, context }) => {
    await skipTour(page);
    await prepareDatasets(page.request, ["fuel"]);
    await openStudy(page, "/study/fuel");
    const dvr = (await panel(page, DVR).boundingBox())!;
    const ir = (await panel(page, IR).boundingBox())!;
    expect(ir.y).toBeGreaterThanOrEqual(dvr.y + dvr.height - 1);
    expect(Math.abs(ir.x - dvr.x)).toBeLessThanOrEqual(1);
    expect(dvr.width).toBeGreaterThan(300);
    // Nothing sticks out sideways: the page never scrolls left and right on a phone.
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    const before = await bothPanels(page);

    const view = (await page.getByRole("group", { name: "Isosurface rendering view" }).boundingBox())!;
    const cdp = await context.newCDPSession(page);
    const at = (fx: number, fy: number) => [{ x: view.x + view.width * fx, y: view.y + view.height * fy }];
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0.4, 0.5) });
    for (let i = 1; i <= 6; i++)
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(0.4 + i * 0.04, 0.5) });
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
    await waitReady(page);
    const after = await bothPanels(page);
    expect(changedFraction(before.dvr, after.dvr)).toBeGreaterThan(0.005);
    expect(changedFraction(before.ir, after.ir)).toBeGreaterThan(0.005);
    await expect(page).toHaveURL(/[?&]view=/);
  });
});

test("every data set of the study set opens in both panels", async ({ page }) => {
  test.setTimeout(600_000);
  await skipTour(page);
  const ids = await studySet(page);
  expect(ids.length).toBeGreaterThanOrEqual(16);
  await prepareDatasets(page.request, ids);
  await page.setViewportSize({ width: 760, height: 560 });
  for (const id of ids) {
    await openStudy(page, `/study/${id}`);
    const { dvr, ir } = await bothPanels(page);
    // At its defaults each data set shows something in each panel (survey item S9: it looks right at first sight).
    expect(coverage(dvr), `${id}: the volume rendering is blank`).toBeGreaterThan(200);
    expect(coverage(ir), `${id}: the isosurface is blank`).toBeGreaterThan(200);
    await expect(page.getByRole("combobox", { name: "Data set" })).toHaveValue(id);
  }
});
