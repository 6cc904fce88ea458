// An over-large volume through the browser path gets an offer to downsample, not a crashed tab
// (apps/web/src/study/local/local-limit.ts, LocalVolumePanel.tsx). The limit is lowered to 64 KiB with the
// browser's vv.local.maxBytes setting, so a 2 MB NRRD generated here stands for a 512³-and-more volume and CI
// never allocates hundreds of megabytes. Accepted, the copy opens halved twice along each axis; declined, nothing
// opens and the panel says why.
import type { Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { nrrdUint16, phantomValues, type Dims } from "./local-files.ts";
import { bothPanels, coverage, studySpec, waitReady } from "./study-page.ts";

studySpec(["fuel"]);
test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => localStorage.setItem("vv.local.maxBytes", "65536"));
});

// 129x97x81 uint16 is 2027186 bytes of voxels; halved once (64x48x40) it is still 245760 > 65536; twice (32x24x20)
// it is 30720, which fits: the offer is a factor of 4.
const DIMS: Dims = [129, 97, 81];
const big = {
  name: "big.nrrd",
  mimeType: "application/octet-stream",
  buffer: nrrdUint16(DIMS, [0.5, 0.5, 1], phantomValues(DIMS, 100, 1500, 3000)),
};
const LIMIT = "64.0 KiB of voxels (lowered by this browser's vv.local.maxBytes setting)";

const localPanel = (page: Page) => page.getByRole("region", { name: "Your own volume" });
const offer = (page: Page) => page.getByRole("alertdialog", { name: "Volume too large" });

test("an over-large volume is offered downsampled, and the copy opens at a quarter of each axis", async ({ page }) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  // The limit is stated before anything is opened.
  await expect(
    localPanel(page).getByText(`nothing is uploaded. Up to ${LIMIT}; larger volumes can be downsampled.`),
  ).toBeVisible();

  await page.getByLabel("Open your own volume").setInputFiles(big);
  await expect(offer(page)).toContainText(
    "big.nrrd is 129×97×81 uint16, 1.9 MiB of voxels: more than this browser can safely hold (64.0 KiB). Open a copy " +
      "downsampled by 4 along each axis (32×24×20)?",
  );
  const accept = offer(page).getByRole("button", { name: "Downsample and open" });
  await expect(accept).toBeFocused();
  await accept.click();

  await expect(page).toHaveURL(/\/study\/local:[0-9a-f]{16}$/, { timeout: 60_000 });
  await waitReady(page);
  await expect(offer(page)).toHaveCount(0);
  // The grid is 32x24x20, and the spacing doubled twice, so the box keeps its size.
  const info = page.locator(".vv-info");
  await expect(info.locator(".vv-info__facts")).toContainText("32 × 24 × 20 samples, spacing 2 × 2 × 4 unit");
  await expect(info).toContainText(
    "Downsampled from 129x97x81 to 32x24x20 (averaging blocks) to fit this browser's memory.",
  );
  const id = new URL(page.url()).pathname.split("/").pop()!;
  const entry = page.getByRole("region", { name: "My volumes" }).locator(`li[data-id="${id}"]`);
  await expect(entry).toContainText("big.nrrd");
  await expect(entry).toContainText("32×24×20 uint16");
  const { dvr, ir } = await bothPanels(page);
  expect(coverage(dvr)).toBeGreaterThan(1000);
  expect(coverage(ir)).toBeGreaterThan(1000);
});

test("declining the offer opens nothing and says why; the drop target states the limit too", async ({ page }) => {
  await page.goto("/study/fuel");
  await waitReady(page);
  // A synthetic drag over the workspace shows the drop target, with what fits; the drop opens the file.
  await page.evaluate((b64) => {
    const data = new DataTransfer();
    data.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], "big.nrrd"));
    const target = document.querySelector(".vv-workspace")!;
    target.dispatchEvent(new DragEvent("dragenter", { dataTransfer: data, bubbles: true, cancelable: true }));
    (window as unknown as { __vvDrop: DataTransfer }).__vvDrop = data;
  }, big.buffer.toString("base64"));
  await expect(page.locator(".vv-local-drop")).toContainText(
    `Drop to open your volume in this browser. Nothing is uploaded.Up to ${LIMIT}; larger volumes can be downsampled.`,
  );
  await page.evaluate(() => {
    const data = (window as unknown as { __vvDrop: DataTransfer }).__vvDrop;
    document
      .querySelector(".vv-workspace")!
      .dispatchEvent(new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
  });
  await expect(page.locator(".vv-local-drop")).toHaveCount(0);
  await expect(offer(page)).toContainText("downsampled by 4 along each axis (32×24×20)?");

  await offer(page).getByRole("button", { name: "Cancel" }).click();
  await expect(offer(page)).toHaveCount(0);
  const notice = localPanel(page).getByRole("status");
  await expect(notice).toContainText(
    `big.nrrd was not opened: its 129×97×81 uint16 voxels take 1.9 MiB, more than this browser can safely hold (up ` +
      `to ${LIMIT}). The data set on screen stays. To open it, pick it again and choose "Downsample and open".`,
  );
  await expect(notice.getByRole("button", { name: "Dismiss" })).toBeFocused();
  // Nothing opened, nothing kept: the data set on screen is the same, and My volumes is empty.
  await expect(page).toHaveURL(/\/study\/fuel$/);
  await expect(page.locator(".vv-study")).toHaveAttribute("data-status", "ready");
  await expect(page.locator(".vv-info__title")).not.toContainText("big.nrrd");
  await expect(page.getByRole("region", { name: "My volumes" })).toContainText(
    "None yet: volumes you open are kept here, in this browser only.",
  );
  await notice.getByRole("button", { name: "Dismiss" }).click();
  await expect(notice).toHaveCount(0);
});
