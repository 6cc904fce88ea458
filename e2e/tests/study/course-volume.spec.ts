// An instructor shares a volume to the course from the study page (a resumable upload, checked by the catalogue's
// importer on the server); a student of the course opens it from the data set menu and both panels draw it; a
// student of another course (launched from an LMS) finds it neither listed nor at any of its URLs; a DICOM series
// shared as a folder (several files, packed into one zip in the browser) is accepted and listed with its grid.
import { resolve } from "node:path";
import type { Browser } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { classroom, quizLink, type Classroom } from "../lti/lms.ts";
import { bothPanels, coverage, skipTour, waitReady } from "./study-page.ts";

const FIXTURE = resolve(import.meta.dirname, "../../fixtures/local-volume.nrrd");
const SERIES = resolve(import.meta.dirname, "../../fixtures/dicom-series");
const TITLE = "Shared phantom";

test.describe.configure({ mode: "serial" });
test.use({ viewport: { width: 1000, height: 720 }, deviceScaleFactor: 0.5 });
let sharedId = "";

async function signedIn(browser: Browser, name: string, role: "student" | "instructor") {
  const context = await browser.newContext();
  const res = await context.request.post("/api/dev/sign-in", { data: { name, role } });
  expect(res.status()).toBe(201);
  const page = await context.newPage();
  await skipTour(page);
  return { context, page };
}

test("an instructor shares a volume; a student of the course opens it from the data set menu", async ({ browser }) => {
  // The server checks the file with the catalogue's importer and builds its outputs in child processes: on a loaded
  // two-core machine that alone can take a minute.
  test.setTimeout(180_000);
  const t0 = Date.now();
  const lap = (what: string) => console.log(`course-volume: ${what} at ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  const instructor = await signedIn(browser, `Volume Sharer ${Date.now()}`, "instructor");
  // The share panel is there before the data set on screen is ready.
  await instructor.page.goto("/study/nucleon");
  const panel = instructor.page.locator(".vv-share-volume");
  await panel.getByText("Share a volume with the course").click();
  await panel.getByLabel("Volume files").setInputFiles(FIXTURE);
  await panel.getByLabel("Title").fill(TITLE);
  await panel.getByLabel("Description for students").fill("A 48³ phantom for the course.");
  await panel.getByRole("button", { name: "Share", exact: true }).click();
  const open = panel.getByRole("status").getByRole("link", { name: `open ${TITLE}` });
  await expect(open).toBeVisible({ timeout: 60_000 });
  sharedId = new URL(await open.evaluate((a) => (a as HTMLAnchorElement).href)).pathname.split("/").pop()!;
  expect(sharedId).toMatch(/^course-[a-z0-9]{12}$/);
  lap("shared");
  await expect(panel.getByRole("listitem").filter({ hasText: TITLE })).toContainText("48×48×48 uint8");
  await instructor.context.close();

  const student = await signedIn(browser, "Course Student", "student");
  // Its derived outputs are built before the page asks (as prepareDatasets does for the catalogue).
  const view = (await (await student.context.request.get(`/api/datasets/${sharedId}`)).json()) as {
    variables: { urls: { similarity: string } }[];
  };
  await expect
    .poll(async () => (await student.context.request.get(view.variables[0]!.urls.similarity)).status(), {
      timeout: 60_000,
      intervals: [500],
    })
    .toBe(200);
  lap("built");
  await student.page.goto("/study/nucleon");
  const menu = student.page.getByLabel("Data set", { exact: true });
  await expect(menu).toBeEnabled();
  await expect(menu.locator('optgroup[label="Shared to this course"] option')).toHaveText([TITLE]);
  await menu.selectOption({ label: TITLE });
  await expect(student.page).toHaveURL(new RegExp(`/study/${sharedId}$`));
  await waitReady(student.page);
  lap("opened");
  const { dvr, ir } = await bothPanels(student.page);
  expect(coverage(dvr)).toBeGreaterThan(1000);
  expect(coverage(ir)).toBeGreaterThan(1000);
  await student.context.close();
});

let c: Classroom | undefined;
test.afterAll(async () => {
  await c?.lms.close();
});

test("a student of another course cannot reach it", async ({ page, baseURL }) => {
  expect(sharedId).not.toBe("");
  c = await classroom(baseURL!);
  const link = quizLink(c, baseURL!);
  await page.goto(c.lms.launchUrl({ userId: c.student.id, courseId: c.course.id, linkId: link.id, mode: "window" }));
  await expect(page).toHaveURL(/\/quiz\/[0-9a-f-]{36}$/);
  const api = page.context().request;
  const listed = (await (await api.get("/api/datasets")).json()) as { datasets: { id: string }[] };
  expect(listed.datasets.map((d) => d.id)).not.toContain(sharedId);
  const statuses: number[] = [];
  for (const path of ["", "/variables/value/volume", "/variables/value/stats.json", "/variables/value/meshes/0"])
    statuses.push((await api.get(`/api/datasets/${sharedId}${path}`)).status());
  expect(statuses).toEqual([404, 404, 404, 404]);
});

test("an instructor shares a DICOM series folder, which is listed with its grid", async ({ browser }) => {
  test.setTimeout(60_000);
  const instructor = await signedIn(browser, `Series Sharer ${Date.now()}`, "instructor");
  await instructor.page.goto("/study/nucleon");
  const panel = instructor.page.locator(".vv-share-volume");
  await panel.getByText("Share a volume with the course").click();
  await panel.getByLabel("Or a folder (a DICOM series)").setInputFiles(SERIES);
  await expect(panel.getByText("12 files chosen")).toBeVisible();
  // The title comes from the folder's name.
  await expect(panel.getByLabel("Title")).toHaveValue("dicom-series");
  await panel.getByRole("button", { name: "Share", exact: true }).click();
  await expect(panel.getByRole("status").getByRole("link", { name: "open dicom-series" })).toBeVisible({
    timeout: 40_000,
  });
  const row = panel.getByRole("listitem").filter({ hasText: "dicom-series" });
  await expect(row).toContainText("32×32×12 int16");
  await instructor.context.close();
});
