// The transfer function editor under the volume rendering and the color picker under the
// isosurface, wired to the study component's store: editing the function changes the volume rendering, recoloring
// the stop around the isovalue changes the isosurface too (the paper's "normalized isovalue indexes the color
// transfer function"), and undo brings the images back exactly.
import { expect, test } from "../../fixtures.ts";
import { studySpec, DVR, IR, bothPanels, changedFraction, openStudy, panel, samePixels } from "./study-page.ts";

studySpec(["fuel"]);

test("editing opacity changes the volume rendering; recoloring changes both; undo restores them", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);

  // Opacity point 5 of 6 (value 0.2305, opacity 0.3): ten arrow presses lift it by 0.1.
  const point = page.getByRole("slider", { name: "Opacity point 5 of 6" });
  await point.focus();
  for (let i = 0; i < 10; i++) await point.press("ArrowUp");
  await expect(point).toHaveAttribute("aria-valuetext", /opacity 0\.4$/);
  const opaque = await bothPanels(page);
  expect(changedFraction(before.dvr, opaque.dvr)).toBeGreaterThan(0.005);
  // Opacity means nothing to the isosurface: its color comes from the color stops only.
  expect(samePixels(before.ir, opaque.ir)).toBe(true);
  await expect(panel(page, DVR).locator('[aria-current="step"]')).toHaveText("Transfer function");

  // The isovalue (58.8 of 255 = 0.23) lies between color stops 3 (0.21) and 4 (0.40): recolor stop 3.
  const stop = page.getByRole("slider", { name: "Color stop 3 of 7" });
  await stop.focus();
  await expect(page.getByRole("heading", { name: "Color of color stop 3" })).toBeVisible();
  const hex = page.getByRole("textbox", { name: "Hex" });
  await hex.fill("00c050");
  await hex.press("Enter");
  await expect(stop).toHaveAttribute("aria-valuetext", /color #00c050$/);
  const green = await bothPanels(page);
  expect(changedFraction(opaque.dvr, green.dvr)).toBeGreaterThan(0.005);
  expect(changedFraction(opaque.ir, green.ir)).toBeGreaterThan(0.01);
  await expect(panel(page, IR).locator('[aria-current="step"]')).toHaveText("Shading");
  // The surface is greener than it was.
  const mean = (d: Uint8Array, c: number) => d.reduce((sum, v, i) => (i % 4 === c ? sum + v : sum), 0);
  expect(mean(green.ir.data, 1) - mean(green.ir.data, 0)).toBeGreaterThan(
    mean(opaque.ir.data, 1) - mean(opaque.ir.data, 0),
  );

  // Undo back to the start (the recolor, then the arrow presses: one step, or a few on a slow machine) gives back
  // the very first pixels.
  const undo = page.getByRole("button", { name: "Undo", exact: true });
  while (await undo.isEnabled()) await undo.click();
  const back = await bothPanels(page);
  expect(samePixels(before.dvr, back.dvr)).toBe(true);
  expect(samePixels(before.ir, back.ir)).toBe(true);
  // Ctrl+Z outside the editor works too (redo with Ctrl+Shift+Z).
  await page.getByRole("heading", { name: "Fuel injection" }).click();
  await expect(point).toHaveAttribute("aria-valuetext", /opacity 0\.3$/);
  await page.keyboard.press("Control+Shift+Z");
  await expect(point).not.toHaveAttribute("aria-valuetext", /opacity 0\.3$/);
});

test("adding a point with the pointer changes the volume rendering", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const before = await bothPanels(page);
  const svg = page.locator(".vv-tf__svg");
  const box = (await svg.boundingBox())!;
  // A press near the top of the plot at 60% of the range adds an opaque point there.
  await page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.12);
  await expect(page.getByRole("slider", { name: /Opacity point \d of 7/ }).first()).toBeVisible();
  const after = await bothPanels(page);
  expect(changedFraction(before.dvr, after.dvr)).toBeGreaterThan(0.005);
  await expect(page.locator(".vv-fold", { has: page.getByRole("button", { name: "Cutting Plane" }) })).toBeVisible();
});
