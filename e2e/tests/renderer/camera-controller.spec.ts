// The camera controller (packages/renderer/README.md, "Viewer") with real input: mouse drag rotates, right drag
// pans, the wheel zooms, keys act, touch pinches and pans; every change reaches onViewChange.
import { DEFAULT_VIEW, type View } from "@volumevisual/quiz-schema";
import { cameraMatrices, projectToPixel, rotateVector } from "@volumevisual/renderer/core";
import { createHeadlessRenderer } from "@volumevisual/renderer/headless";
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";

const start: View = { ...DEFAULT_VIEW, rotation: [0, 0, 0, 1] };
const panel = { width: 200, height: 200 };

test.beforeEach(async ({ page }) => {
  await createHeadlessRenderer({ page, width: 64, height: 64 });
  await page.evaluate((v) => window.volumeVisualHarness!.controller.attach(v), start);
});
const view = (page: Page) => page.evaluate(() => window.volumeVisualHarness!.controller.view());

test("a left drag rotates, a right drag pans with the pointer, the wheel zooms", async ({ page }) => {
  await page.mouse.move(100, 100);
  await page.mouse.down();
  await page.mouse.move(140, 100, { steps: 4 });
  await page.mouse.up();
  const rotated = await view(page);
  expect(rotateVector(rotated.rotation, [0, 0, 1])[0]).toBeGreaterThan(0.5);

  const before = projectToPixel(cameraMatrices(rotated, panel), panel, [0, 0, 0]);
  await page.mouse.move(100, 100);
  await page.mouse.down({ button: "right" });
  await page.mouse.move(130, 80, { steps: 3 });
  await page.mouse.up({ button: "right" });
  const panned = await view(page);
  const after = projectToPixel(cameraMatrices(panned, panel), panel, [0, 0, 0]);
  expect(after[0] - before[0]).toBeCloseTo(30, 3);
  expect(after[1] - before[1]).toBeCloseTo(-20, 3);

  await page.mouse.move(100, 100);
  await page.mouse.wheel(0, -200);
  await expect.poll(async () => (await view(page)).scale).toBeGreaterThan(panned.scale * 1.2);
  const sources = await page.evaluate(() => window.volumeVisualHarness!.controller.sources());
  expect(new Set(sources)).toEqual(new Set(["pointer", "wheel"]));
});

test("keys rotate, zoom and reset once the panel has focus", async ({ page }) => {
  await page.locator("#controller-target").focus();
  await page.keyboard.press("ArrowRight");
  expect((await view(page)).rotation).not.toEqual(start.rotation);
  await page.keyboard.press("+");
  expect((await view(page)).scale).toBeCloseTo(1.1, 9);
  await page.keyboard.press("Home");
  expect(await view(page)).toEqual(start);
});

test("two fingers pinch to zoom about their midpoint and pan; one finger rotates", async ({ page }) => {
  await page.evaluate(() =>
    window.volumeVisualHarness!.controller.touch([
      [
        [80, 100],
        [60, 100],
      ],
      [
        [120, 100],
        [140, 100],
      ],
    ]),
  );
  const pinched = await view(page);
  expect(pinched.scale).toBeCloseTo(2, 6);
  expect(pinched.rotation).toEqual(start.rotation);
  await page.evaluate(() =>
    window.volumeVisualHarness!.controller.touch([
      [
        [50, 100],
        [90, 100],
      ],
    ]),
  );
  expect((await view(page)).rotation).not.toEqual(start.rotation);
});
