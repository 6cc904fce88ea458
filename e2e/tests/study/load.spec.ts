// The study set in the menu, /study opening the first of it, switching data sets and
// variables, loading progress (the volume's bytes, the server's build), and no stale volume after a switch.
import { expect, test } from "../../fixtures.ts";
import {
  studySpec,
  DVR,
  bothPanels,
  openStudy,
  panel,
  panelPixels,
  prepareDatasets,
  samePixels,
  waitReady,
} from "./study-page.ts";

studySpec(["fuel", "nucleon", "neghip"]);

test("the data set menu holds the study set, medical and scientific; /study opens its first entry", async ({
  page,
}) => {
  await page.goto("/study");
  const menu = page.getByRole("combobox", { name: "Data set" });
  await expect(menu.locator("optgroup")).toHaveCount(2);
  await expect(menu.locator('optgroup[label="Medical"] option').first()).toHaveText(
    "Brain MRI after a stroke (T1, T2, FLAIR)",
  );
  await expect(menu.locator('optgroup[label="Scientific"] option', { hasText: "Fuel injection" })).toHaveCount(1);
  // Quiz data sets are kept for quizzes.
  await expect(menu.locator("option", { hasText: "Bonsai" })).toHaveCount(0);
  await expect(page).toHaveURL(/\/study\/mri-brain-stroke$/);
  await expect(menu).toHaveValue("mri-brain-stroke");
  await expect(page.getByRole("group", { name: "Variable" }).getByRole("radio")).toHaveCount(3);
});

test("switching data sets mid-load never leaves the old volume on screen", async ({ page, context }) => {
  await openStudy(page, "/study/fuel");
  let release!: () => void;
  const held = new Promise<void>((r) => (release = r));
  await page.route("**/api/datasets/nucleon/variables/value/volume", async (route) => {
    await held;
    await route.continue().catch(() => undefined);
  });
  await page.getByRole("combobox", { name: "Data set" }).selectOption({ label: "Nucleon in an oxygen nucleus" });
  await expect(page).toHaveURL(/\/study\/nucleon$/);
  const status = panel(page, DVR).getByRole("status").filter({ hasText: "Loading the volume" });
  await expect(status).toBeVisible();
  // Nothing of the fuel volume is left: the panel shows its background only (the status card hidden, through the
  // CSSOM: a screenshot's `style` option adds a <style> element, which the page's Content-Security-Policy refuses).
  const cards = panel(page, DVR).locator(".vv-panel-status");
  const setVisibility = (v: string) =>
    cards.evaluateAll((els, value) => els.forEach((e) => ((e as HTMLElement).style.visibility = value)), v);
  await setVisibility("hidden");
  const shot = await panel(page, DVR)
    .getByRole("group", { name: "Direct volume rendering view" })
    .screenshot({ path: "/tmp/vv-study/stale.png" });
  await setVisibility("");
  const blank = await page.evaluate(async (b64) => {
    const bitmap = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))]));
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext("2d")!;
    ctx.drawImage(bitmap, 0, 0);
    const d = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    let off = 0;
    // The panel's 1-pixel frame is not the picture: look inside it.
    for (let y = 2; y < bitmap.height - 2; y++)
      for (let x = 2; x < bitmap.width - 2; x++) {
        const i = (y * bitmap.width + x) * 4;
        if (d[i]! < 245 || d[i + 1]! < 245 || d[i + 2]! < 245) off++;
      }
    return off;
  }, shot.toString("base64"));
  expect(blank).toBe(0);

  // Switch again before the nucleon volume arrives, then let it arrive: it must never be shown.
  await page.getByRole("combobox", { name: "Data set" }).selectOption({ label: "Iron protein potential (neghip)" });
  await expect(page).toHaveURL(/\/study\/neghip$/);
  release();
  await waitReady(page);
  const shown = await bothPanels(page);
  const fresh = await context.newPage();
  await openStudy(fresh, "/study/neghip");
  expect(samePixels(shown.dvr, await panelPixels(fresh, DVR))).toBe(true);
  await fresh.close();

  // The back button returns to the data set before.
  await page.goBack();
  await expect(page).toHaveURL(/\/study\/nucleon$/);
  await waitReady(page);
  await expect(page.getByRole("heading", { name: "Nucleon in an oxygen nucleus" })).toBeVisible();
});

test("while the server prepares the similarity map, its progress shows; then the representatives appear", async ({
  page,
  consoleErrors,
}) => {
  // The first answer for the similarity map is the server's 503 with the build's progress (routes/datasets.ts).
  // It keeps answering so until the test has seen the progress, however long the page takes to get there.
  let building = true;
  let answered503 = 0;
  await page.route("**/api/datasets/nucleon/variables/value/similarity.json", async (route) => {
    if (!building) return route.continue();
    answered503++;
    await route.fulfill({
      status: 503,
      headers: { "retry-after": "1", "content-type": "application/json" },
      body: JSON.stringify({
        error: { code: "building", message: "Nucleon is being prepared: similarity, 40% done." },
        build: { state: "building", stage: "similarity", fraction: 0.4 },
      }),
    });
  });
  await page.goto("/study/nucleon");
  await expect(
    page.getByRole("status").filter({ hasText: "computing the isosurface similarity map, 40%" }),
  ).toBeVisible();
  building = false;
  await waitReady(page);
  await expect(page.getByRole("slider", { name: "Isovalue", exact: true })).toHaveAttribute(
    "aria-valuetext",
    /representative 4 of 6$/,
  );
  // Chromium logs every 503 as a console error; these were expected (and nothing else).
  const expected = consoleErrors.filter((e) => /status of 503/.test(e));
  expect(expected.length).toBe(answered503);
  consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !/status of 503/.test(e)));
});

test("a multivariate data set offers its variables; choosing one loads it into both panels", async ({ page }) => {
  await openStudy(page, "/study/fuel");
  await expect(page.getByRole("group", { name: "Variable" })).toHaveCount(0);
  await prepareDatasets(page.request, ["climate"]);
  await openStudy(page, "/study/climate");
  const before = await panelPixels(page, DVR);
  await page.getByRole("radio", { name: "Temperature (TEMP)" }).check();
  await expect(page).toHaveURL(/\/study\/climate\?var=temp$/);
  await waitReady(page);
  const after = await panelPixels(page, DVR);
  expect(samePixels(before, after)).toBe(false);
  await expect(page.getByText("Temperature (TEMP): 0 to 255")).toBeVisible();
});
