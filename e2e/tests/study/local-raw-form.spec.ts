// A headerless raw file through the browser path (apps/web/src/study/local/LocalRawForm.tsx): the form comes
// prefilled by the guesses from the file's size and first bytes (packages/volume raw-guesses.ts), the student
// corrects the dimensions, voxel type, byte order and spacing, a size that does not match the bytes is said at
// once and loses nothing typed, and the corrected layout opens in both panels with the grid and values it has.
import type { Locator } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { phantomValues, rawUint16 } from "./local-files.ts";
import { bothPanels, coverage, studySpec, waitReady } from "./study-page.ts";

studySpec(["fuel"]);

// 64x48x40 uint16, big-endian: background 100, box 1500, sphere 3000. 245760 bytes, which the guesses read first
// as 64x64x60 uint8, so every field of the form needs a correction.
const DIMS = [64, 48, 40] as const;
const scan = {
  name: "scan.raw",
  mimeType: "application/octet-stream",
  buffer: rawUint16(phantomValues(DIMS, 100, 1500, 3000), "big"),
};

async function fieldValues(form: Locator) {
  const value = (label: string) => form.getByLabel(label, { exact: true }).inputValue();
  return {
    dims: [await value("Dimension x"), await value("Dimension y"), await value("Dimension z")],
    type: await form.getByLabel("Voxel type").inputValue(),
    endian: await form.getByLabel("Byte order").inputValue(),
    spacing: [await value("Spacing x"), await value("Spacing y"), await value("Spacing z")],
  };
}

test("a student opens a headerless raw file: guessed layout, corrected, a wrong size said, opened in both panels", async ({
  page,
}) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  await page.getByLabel("Open your own volume").setInputFiles(scan);

  const form = page.getByRole("form", { name: "scan.raw has no header (245760 bytes). How are its voxels laid out?" });
  await expect(form).toBeVisible();
  // Prefilled by the best guess from the size; the next ones are a click away.
  await expect(form.getByText("Prefilled: 60 slices of 64x64, uint8.")).toBeVisible();
  expect(await fieldValues(form)).toEqual({
    dims: ["64", "64", "60"],
    type: "uint8",
    endian: "little",
    spacing: ["1", "1", "1"],
  });
  await expect(form.locator(".vv-local__guesses button")).toHaveText([
    "64×64×60 uint8",
    "64×64×30 uint16",
    "64×64×30 int16",
    "32×32×60 uint32",
  ]);
  await expect(form.getByRole("alert")).toHaveCount(0);

  // The student corrects every field, and mistypes the last dimension.
  await form.getByLabel("Voxel type").selectOption("uint16");
  await form.getByLabel("Byte order").selectOption("big");
  await form.getByLabel("Spacing y").fill("0.5");
  await form.getByLabel("Spacing z").fill("1.25");
  await form.getByLabel("Dimension y").fill("48");
  await form.getByLabel("Dimension z").fill("41");
  const open = form.getByRole("button", { name: "Open", exact: true });
  await expect(form.getByRole("alert")).toHaveText("64×48×41 of uint16 needs 251904 bytes; the file has 245760.");
  await expect(open).toBeDisabled();
  // Enter does not submit it either, and nothing typed is lost.
  await form.getByLabel("Dimension z").press("Enter");
  await expect(form).toBeVisible();
  const typed = { dims: ["64", "48", "41"], type: "uint16", endian: "big", spacing: ["1", "0.5", "1.25"] };
  expect(await fieldValues(form)).toEqual(typed);
  await expect(page).toHaveURL(/\/study\/fuel$/);

  await form.getByLabel("Dimension z").fill("40");
  await expect(form.getByRole("alert")).toHaveCount(0);
  expect(await fieldValues(form)).toEqual({ ...typed, dims: ["64", "48", "40"] });
  await open.click();

  await expect(page).toHaveURL(/\/study\/local:[0-9a-f]{16}$/, { timeout: 60_000 });
  await waitReady(page);
  // The grid, spacing and values as corrected: a wrong byte order would read 25,600 to 56,325.
  const info = page.locator(".vv-info__facts");
  await expect(info).toContainText("64 × 48 × 40 samples, spacing 1 × 0.5 × 1.25 unit");
  await expect(info).toContainText("100 to 3,000 (uint16)");
  const id = new URL(page.url()).pathname.split("/").pop()!;
  const entry = page.getByRole("region", { name: "My volumes" }).locator(`li[data-id="${id}"]`);
  await expect(entry).toContainText("scan.raw");
  await expect(entry).toContainText("64×48×40 uint16");
  const { dvr, ir } = await bothPanels(page);
  expect(coverage(dvr)).toBeGreaterThan(1000);
  expect(coverage(ir)).toBeGreaterThan(1000);
});
