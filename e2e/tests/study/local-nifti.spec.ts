// A NIfTI-1 file (.nii.gz) through the browser path, as a student brings an MRI: the phantom as 16-bit voxels with
// a rescale slope and intercept in its header, read in the worker, opened in both panels with the grid, spacing and
// rescaled values the header gives.
import { createVolume } from "@volumevisual/volume";
import { niftiFile } from "@volumevisual/volume/testing";
import { expect, test } from "../../fixtures.ts";
import { phantomValues } from "./local-files.ts";
import { bothPanels, coverage, studySpec, waitReady } from "./study-page.ts";

studySpec(["fuel"]);

test("a student opens a NIfTI file: rescaled values, its grid and spacing, drawn in both panels", async ({ page }) => {
  // Stored 50, 750, 1500; slope 2 and intercept 0 make them 100, 1,500 and 3,000 (a file read without its rescale
  // would say 50 to 1,500).
  const dims = [40, 32, 24] as const;
  const volume = createVolume({
    dims: [...dims],
    spacing: [0.75, 0.75, 1.5],
    type: "uint16",
    data: Uint16Array.from(phantomValues(dims, 50, 750, 1500)),
  });
  const { file } = await niftiFile(volume, { gzip: true, slope: 2, intercept: 0 });
  await page.goto("/study/fuel");
  await waitReady(page);
  await page
    .getByLabel("Open your own volume")
    .setInputFiles({ name: "brain.nii.gz", mimeType: "application/gzip", buffer: Buffer.from(file) });
  await expect(page).toHaveURL(/\/study\/local:[0-9a-f]{16}$/, { timeout: 60_000 });
  await waitReady(page);
  const info = page.locator(".vv-info__facts");
  await expect(info).toContainText("40 × 32 × 24 samples, spacing 0.75 × 0.75 × 1.5");
  await expect(info).toContainText("100 to 3,000");
  const { dvr, ir } = await bothPanels(page);
  expect(coverage(dvr)).toBeGreaterThan(1000);
  expect(coverage(ir)).toBeGreaterThan(1000);
});
