// Every control changes the panels as it should, read from the panels' own saved
// images. Both panels follow the shared view, cutting and lighting; the sampling rate changes the volume rendering
// only, the isovalue the isosurface only; the superimposed view draws the surface inside the volume.
import { expect, test } from "../../fixtures.ts";
import {
  studySpec,
  DVR,
  IR,
  bothPanels,
  changedFraction,
  coverage,
  openStudy,
  panel,
  samePixels,
} from "./study-page.ts";

studySpec(["fuel"]);

test("cutting removes part of the volume in both panels", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);
  expect(coverage(before.dvr)).toBeGreaterThan(1000);
  expect(coverage(before.ir)).toBeGreaterThan(1000);
  const xMax = page.getByRole("slider", { name: "X max", exact: true });
  await xMax.focus();
  for (let i = 0; i < 5; i++) await xMax.press("PageDown");
  await expect(xMax).toHaveAttribute("aria-valuetext", /^50%, slice 32 of 63$/);
  const after = await bothPanels(page);
  expect(coverage(after.dvr)).toBeLessThan(coverage(before.dvr) * 0.8);
  expect(coverage(after.ir)).toBeLessThan(coverage(before.ir) * 0.8);
  // What is left is unchanged: cutting only takes away.
  expect(coverage(after.ir)).toBeGreaterThan(200);
  await expect(page.getByTestId("pipeline-dvr")).toContainText("Rays only take samples inside the kept box");
  await expect(panel(page, DVR).locator('[aria-current="step"]')).toHaveText("Sampling");
});

test("lighting off changes the volume's shading; lighting sliders change both panels", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  await page.getByRole("button", { name: "Lighting Parameters" }).click();
  const before = await bothPanels(page);
  await page.getByRole("switch", { name: "Lighting" }).uncheck();
  const unlit = await bothPanels(page);
  expect(changedFraction(before.dvr, unlit.dvr)).toBeGreaterThan(0.01);
  // The isosurface is always lit (renderer README), so only the volume rendering changes.
  expect(samePixels(before.ir, unlit.ir)).toBe(true);
  await expect(panel(page, DVR).locator('[aria-current="step"]')).toHaveText("Compositing");

  await page.getByRole("switch", { name: "Lighting" }).check();
  await page.getByRole("slider", { name: "Ambient", exact: true }).fill("0.9");
  const ambient = await bothPanels(page);
  expect(changedFraction(before.dvr, ambient.dvr)).toBeGreaterThan(0.01);
  expect(changedFraction(before.ir, ambient.ir)).toBeGreaterThan(0.01);
  await expect(panel(page, IR).locator('[aria-current="step"]')).toHaveText("Shading");
});

test("sampling rate changes the volume rendering and not the isosurface", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  await page.getByRole("button", { name: "Volume Rendering" }).click();
  const before = await bothPanels(page);
  const rate = page.getByRole("slider", { name: "Sampling Rate", exact: true });
  await expect(rate).toHaveAttribute("aria-valuetext", "1.00: a sample every 0.50 voxel (0.1 to 16)");
  await rate.focus();
  for (let i = 0; i < 4; i++) await rate.press("PageDown");
  const after = await bothPanels(page);
  expect(changedFraction(before.dvr, after.dvr)).toBeGreaterThan(0.005);
  expect(samePixels(before.ir, after.ir)).toBe(true);
  await expect(page.getByTestId("pipeline-ir")).toHaveText("This control does not change this technique's image.");
});

test("viewing: sliders, projection and axes change both panels the same way; a drag on one turns both", async ({
  page,
}) => {
  await openStudy(page, "/study/fuel");
  await page.getByRole("button", { name: "Viewing Parameters" }).click();
  let last = await bothPanels(page);
  const expectBothChanged = async (least = 0.005) => {
    const now = await bothPanels(page);
    expect(changedFraction(last.dvr, now.dvr)).toBeGreaterThan(least);
    expect(changedFraction(last.ir, now.ir)).toBeGreaterThan(least);
    last = now;
  };
  await page.getByRole("slider", { name: "Translate X", exact: true }).fill("0.5");
  await expectBothChanged();
  const scale = page.getByRole("slider", { name: "Scale", exact: true });
  await scale.focus();
  await scale.press("PageUp");
  await expectBothChanged();
  await page.getByRole("radio", { name: "Orthographic" }).check();
  await expectBothChanged();
  await page.getByRole("switch", { name: "Axes" }).check();
  // Three thin lines.
  await expectBothChanged(0.0005);

  // A drag in the isosurface panel rotates the shared view: the volume rendering turns too.
  const view = page.getByRole("group", { name: "Isosurface rendering view" });
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4, { steps: 6 });
  await page.mouse.up();
  await expectBothChanged();
  // And the keyboard on the volume rendering panel, too.
  await page.getByRole("group", { name: "Direct volume rendering view" }).press("ArrowLeft");
  await expectBothChanged();
});

test("isovalue steps through the representatives, changing the isosurface only", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);
  const iso = page.getByRole("slider", { name: "Isovalue", exact: true });
  await expect(iso).toHaveAttribute("aria-valuetext", "58.8, representative 2 of 6");
  await iso.press("ArrowRight");
  await expect(iso).toHaveAttribute("aria-valuetext", "92.6, representative 3 of 6");
  await expect(page.locator(".vv-study")).toHaveAttribute("data-status", "ready");
  const after = await bothPanels(page);
  expect(changedFraction(before.ir, after.ir)).toBeGreaterThan(0.005);
  expect(samePixels(before.dvr, after.dvr)).toBe(true);
  await expect(panel(page, IR).locator('[aria-current="step"]')).toHaveText("Marching cubes");
  // The similarity map's markers choose a representative as well.
  await page.getByRole("button", { name: "Show isovalue 28.9" }).click();
  await expect(iso).toHaveAttribute("aria-valuetext", "28.9, representative 1 of 6");
});

test("superimposed draws the isosurface inside the volume rendering", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);
  await page.getByRole("radio", { name: "Superimposed" }).check();
  await expect(panel(page, DVR)).toHaveAttribute("data-mode", "superimposed");
  const after = await bothPanels(page);
  expect(changedFraction(before.dvr, after.dvr)).toBeGreaterThan(0.005);
  expect(samePixels(before.ir, after.ir)).toBe(true);
  await expect(page.getByTestId("pipeline-dvr")).toContainText("rays stop at the opaque isosurface");
});

test("a click on a panel focuses it, so the arrow keys turn the view at once", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);
  const view = page.getByRole("group", { name: "Isosurface rendering view" });
  const box = (await view.boundingBox())!;
  // A plain click, no drag: the view stays as it was, but the panel takes the keyboard.
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(view).toBeFocused();
  await page.keyboard.press("ArrowLeft");
  const after = await bothPanels(page);
  expect(changedFraction(before.dvr, after.dvr)).toBeGreaterThan(0.005);
  expect(changedFraction(before.ir, after.ir)).toBeGreaterThan(0.005);
});
