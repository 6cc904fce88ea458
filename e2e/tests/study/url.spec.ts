// The whole view state is in the address, so a shared link restores the same pixels;
// Reset All brings back the data set's defaults (and the bare address), and can be undone.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { studySpec, bothPanels, openStudy, samePixels, waitReady } from "./study-page.ts";

studySpec(["fuel"]);

async function changeEverything(page: Page) {
  await page.getByRole("slider", { name: "Y max", exact: true }).fill("0.7");
  await page.getByRole("button", { name: "Lighting Parameters" }).click();
  await page.getByRole("slider", { name: "Specular", exact: true }).fill("0.9");
  await page.getByRole("button", { name: "Viewing Parameters" }).click();
  await page.getByRole("slider", { name: "Translate Y", exact: true }).fill("-0.3");
  await page.getByRole("button", { name: "Volume Rendering" }).click();
  const rate = page.getByRole("slider", { name: "Sampling Rate", exact: true });
  await rate.focus();
  await rate.press("PageUp");
  await page.getByRole("slider", { name: "Isovalue", exact: true }).press("ArrowRight");
  const point = page.getByRole("slider", { name: "Opacity point 5 of 6" });
  await point.focus();
  await point.press("Shift+ArrowUp");
  const view = page.getByRole("group", { name: "Direct volume rendering view" });
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 37, box.y + box.height / 2 - 23, { steps: 5 });
  await page.mouse.up();
  await page.getByRole("radio", { name: "Superimposed" }).check();
  await waitReady(page);
}

test("a shared link opens exactly the same view: the same pixels in both panels", async ({ page, context }) => {
  await openStudy(page, "/study/fuel");
  await changeEverything(page);
  await expect(page).toHaveURL(/[?&]mode=super&/);
  await expect(page).toHaveURL(/[?&]cut=0,1,0,0.7,0,1&/);
  const shown = await bothPanels(page);
  const link = page.url();

  const other = await context.newPage();
  await openStudy(other, link);
  const opened = await bothPanels(other);
  expect(samePixels(shown.dvr, opened.dvr)).toBe(true);
  expect(samePixels(shown.ir, opened.ir)).toBe(true);
  await expect(other.getByRole("slider", { name: "Y max", exact: true })).toHaveAttribute("aria-valuetext", /^70%/);
  await expect(other.getByRole("radio", { name: "Superimposed" })).toBeChecked();
  expect(other.url()).toBe(link);
  await other.close();
});

test("Reset All restores the defaults and the bare address; Undo reset brings the changes back", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  const initial = await bothPanels(page);
  await changeEverything(page);
  const changed = await bothPanels(page);
  expect(samePixels(initial.dvr, changed.dvr)).toBe(false);

  await page.getByRole("button", { name: "Reset All" }).click();
  await waitReady(page);
  const reset = await bothPanels(page);
  expect(samePixels(initial.dvr, reset.dvr)).toBe(true);
  expect(samePixels(initial.ir, reset.ir)).toBe(true);
  await expect(page).toHaveURL(/\/study\/fuel$/);
  await expect(page.getByRole("radio", { name: "Side by side" })).toBeChecked();

  await page.getByRole("button", { name: "Undo reset" }).click();
  await waitReady(page);
  const undone = await bothPanels(page);
  expect(samePixels(changed.dvr, undone.dvr)).toBe(true);
  expect(samePixels(changed.ir, undone.ir)).toBe(true);
});

test("a link with parts that do not parse opens with those parts at their defaults, and says so", async ({ page }) => {
  await openStudy(page, "/study/fuel?v=1&cut=0,1,9,9,0,1&rate=banana&axes=1");
  const notice = page.getByRole("status").filter({ hasText: "Parts of this link could not be read" });
  await expect(notice).toContainText("cutting planes");
  await expect(notice).toContainText("sampling rate");
  await expect(notice).not.toContainText("axes");
  await expect(page.getByRole("slider", { name: "Y max", exact: true })).toHaveAttribute("aria-valuetext", /^100%/);
  await page.getByRole("button", { name: "Viewing Parameters" }).click();
  await expect(page.getByRole("switch", { name: "Axes" })).toBeChecked();
});
