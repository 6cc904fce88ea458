// `node --import tsx apps/web/harness/statistics-render.ts [students]`: how long the statistics page takes to show
// a large class (default 500 students x 21 questions, split in two groups, with the survey), in Debian's Chromium
// against the production build, the API answered with the page's own fixture (apps/web/src/analytics/fixtures/).
// Prints the time from navigation to the page's tables on screen, the main thread's busy time, and the longest
// task; then the same after scrolling to the bottom, when the lazily drawn plots render. Never gates on time.
// STATS_SCREENSHOT=<file.png> also saves the whole page.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { extname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "@volumevisual/renderer/chromium";
import { statisticsFixture, studentTagsFixture } from "../src/analytics/fixtures/statistics-fixture.ts";

const root = fileURLToPath(new URL("../../../", import.meta.url));
const students = Number(process.argv[2] ?? 500);
const outDir = mkdtempSync(join(tmpdir(), "vv-stats-harness-"));
const TYPES: Record<string, string> = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css" };
const id = "7d3f8a52-4c1e-4b8e-9a55-0f4d2d8b6c11";

execFileSync(
  process.execPath,
  [join(root, "node_modules/vite/bin/vite.js"), "build", "--outDir", outDir, "--logLevel", "warn"],
  {
    cwd: join(root, "apps/web"),
    stdio: "inherit",
  },
);
const body = JSON.stringify(statisticsFixture({ students }));
writeFileSync(join(outDir, "fixture-size.txt"), String(body.length));

const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.route("http://harness.test/**", (route) => {
    const url = new URL(route.request().url());
    if (url.pathname.startsWith("/api/") && url.pathname.endsWith("/statistics"))
      return route.fulfill({ body, contentType: "application/json" });
    if (url.pathname.endsWith("/student-tags"))
      return route.fulfill({ body: JSON.stringify(studentTagsFixture(students)), contentType: "application/json" });
    if (url.pathname.startsWith("/api/")) return route.fulfill({ status: 404, body: "{}" });
    const path = extname(url.pathname) ? url.pathname : "/index.html";
    return route.fulfill({ body: readFileSync(join(outDir, path)), contentType: TYPES[extname(path)] ?? "text/plain" });
  });
  await page.addInitScript(() => {
    const w = window as unknown as { longest: number };
    w.longest = 0;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.longest = Math.max(w.longest, e.duration);
    }).observe({ type: "longtask", buffered: true });
  });
  page.on("pageerror", (err) => console.error(`page error: ${err.message}`));
  page.on("console", (m) => m.type() === "error" && console.error(`console: ${m.text()}`));
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Performance.enable");
  const busy = async () =>
    (await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "TaskDuration")?.value ?? 0;

  const t0 = Date.now();
  const busy0 = await busy();
  await page.goto(`http://harness.test/placements/${id}/statistics?group=survey%3Avisualization-course`);
  await page
    .getByRole("heading", { name: /^Statistics: / })
    .waitFor({ timeout: 20_000 })
    .catch(async (err: unknown) => {
      console.error((await page.locator("body").innerText()).slice(0, 2000));
      throw err;
    });
  await page.locator('[data-table="questions-2"]').waitFor();
  const shown = Date.now() - t0;
  const busyShown = (await busy()) - busy0;
  const longest = await page.evaluate(() => (window as unknown as { longest: number }).longest);

  await page.evaluate(() => ((window as unknown as { longest: number }).longest = 0));
  const busy1 = await busy();
  const t1 = Date.now();
  for (let i = 0; i < 40; i++) {
    await page.mouse.wheel(0, 1500);
    await page.waitForTimeout(50);
  }
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const scrolled = Date.now() - t1;
  const busyScroll = (await busy()) - busy1;
  const longestAll = await page.evaluate(() => (window as unknown as { longest: number }).longest);
  const shot = process.env["STATS_SCREENSHOT"];
  if (shot) await page.screenshot({ path: shot, fullPage: true });
  const svgs = await page.locator("svg").count();
  const pending = await page.getByText("Drawing when scrolled into view…").count();
  console.log(
    `${students} students x 21 questions, 3 groups (reply ${(body.length / 1024).toFixed(0)} KiB): ` +
      `tables on screen ${shown} ms after navigation (main thread busy ${(busyShown * 1000).toFixed(0)} ms, longest task ${longest.toFixed(0)} ms); ` +
      `scrolling through every plot ${scrolled} ms (busy ${(busyScroll * 1000).toFixed(0)} ms, longest task ${longestAll.toFixed(0)} ms); ` +
      `${svgs} SVGs drawn, ${pending} still waiting`,
  );
} finally {
  await browser.close();
  rmSync(outDir, { recursive: true, force: true });
}
