// A volume of one's own, 256^3 uint8, opened on /study in headless Chromium on SwiftShader: from the file drop to the
// first DVR frame, and to its similarity map and representatives, all computed in the browser's Web Workers, beside
// the server-side build of the same voxels by the catalogue's pipeline (`npm run datasets -- build`), timed in the
// same run. The browser times come from the page's own marks (apps/web/src/study/local/: "vv:local:dropped",
// "vv:local:similarity-done", "vv:local:first-dvr-frame"). A bench, not a test: nothing here gates CI on time.
//   npm run bench -- local-volume
//   SERVER=off npm run bench -- local-volume     the browser side only
// Writes test-results/bench/local-volume.json.
import { spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { cpus, loadavg, tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { gunzipSync } from "node:zlib";
import type { Page } from "@playwright/test";
import { expect, test } from "../fixtures.ts";
import { prepareDatasets, skipTour } from "../tests/study/study-page.ts";

const repo = resolve(dirname(fileURLToPath(import.meta.url)), "../..");

/** Seconds, from the issue this bench measures against. */
const TARGET = { firstDvr: 10, similarity: 30 };

/** How long one mark may take to appear; far above the targets so a slow run still reports its numbers. */
const MARK_TIMEOUT = 600_000;

/**
 * The foot (a real 256^3 uint8 scan) as a user would bring it: one NRRD with raw encoding, written from the shipped
 * gzip NRRD by inflating its payload, so the browser reads the same voxels the catalogue ships.
 */
function writeFootNrrd(folder: string): string {
  const shipped = readFileSync(resolve(repo, "datasets/volumes/foot/value.nrrd"));
  const end = shipped.indexOf("\n\n");
  const header = shipped.subarray(0, end).toString("latin1");
  expect(header).toMatch(/^sizes: 256 256 256$/m);
  expect(header).toMatch(/^type: uint8$/m);
  const voxels = gunzipSync(shipped.subarray(end + 2));
  expect(voxels.length).toBe(256 ** 3);
  const file = join(folder, "foot-256.nrrd");
  const raw = header.replace(/^encoding: .*$/m, "encoding: raw").replace(/^# .*\n/gm, "");
  writeFileSync(file, Buffer.concat([Buffer.from(`${raw}\n\n`, "latin1"), voxels]));
  return file;
}

/**
 * The start time (ms on the page's clock) of the first mark `name`. Fails at once with the panel's message when the
 * pipeline reports a failure instead, and after MARK_TIMEOUT when nothing comes.
 */
async function mark(page: Page, name: string): Promise<number> {
  const marked = page
    .waitForFunction((name) => performance.getEntriesByName(name, "mark")[0]?.startTime ?? null, name, {
      timeout: MARK_TIMEOUT,
      polling: 100,
    })
    .then(async (handle) => (await handle.jsonValue()) as number);
  const alert = page.getByRole("region", { name: "Your own volume" }).getByRole("alert").first();
  const failed = alert.waitFor({ state: "visible", timeout: MARK_TIMEOUT }).then(async () => {
    throw new Error(`waiting for ${name}, the page said: ${(await alert.innerText()).replace(/\s+/g, " ")}`);
  });
  // Whichever settles first; the other is left to time out unobserved.
  marked.catch(() => undefined);
  failed.catch(() => undefined);
  return Promise.race([marked, failed]);
}

interface ServerBuild {
  /** The whole `build` command, node start included. */
  wall: number;
  /** The pipeline's own time for this data set (its "done" event). */
  pipeline: number;
  /** From the first similarity progress event to the first meshes event. */
  similarity: number | null;
  /** Seconds per pipeline stage (load, stats, similarity, meshes, write), from the progress events' arrival. */
  stages: Record<string, number>;
}

/** Runs `npm run datasets -- ARGS` from the repository; resolves with its stdout lines and their arrival times. */
function datasets(args: string[]): Promise<{ lines: { at: number; text: string }[]; wall: number }> {
  return new Promise((done, fail) => {
    const started = performance.now();
    const child = spawn("npm", ["run", "-s", "datasets", "--", ...args], { cwd: repo, env: process.env });
    const lines: { at: number; text: string }[] = [];
    let rest = "";
    let stderr = "";
    child.stdout.on("data", (chunk: Buffer) => {
      const parts = (rest + chunk.toString("utf8")).split("\n");
      rest = parts.pop()!;
      for (const text of parts) lines.push({ at: performance.now(), text });
    });
    child.stderr.on("data", (chunk: Buffer) => (stderr += chunk.toString("utf8")));
    child.on("error", fail);
    child.on("close", (code) =>
      code === 0
        ? done({ lines, wall: (performance.now() - started) / 1000 })
        : fail(new Error(`datasets ${args[0]} exited ${code}: ${stderr.slice(-2000)}`)),
    );
  });
}

/** The catalogue's pipeline on the same file: imported into a throwaway catalogue, then built into a throwaway cache. */
async function serverBuild(file: string, folder: string): Promise<ServerBuild> {
  const root = join(folder, "root");
  await datasets(["import", file, "--id", "bench-foot", "--root", root, "--domain", "medical"]);
  const { lines, wall } = await datasets([
    "build",
    "bench-foot",
    "--root",
    root,
    "--cache",
    join(folder, "cache"),
    "--force",
    "--json",
  ]);
  const events = lines
    .filter((l) => l.text.startsWith("{"))
    .map((l) => ({ at: l.at, ...(JSON.parse(l.text) as { event: string; stage?: string; seconds?: number }) }));
  const done = events.find((e) => e.event === "done");
  if (!done || typeof done.seconds !== "number") throw new Error("the build reported no done event");
  const first = (stage: string) => events.find((e) => e.event === "progress" && e.stage === stage)?.at;
  const [from, to] = [first("similarity"), first("meshes")];
  const starts = ["load", "stats", "similarity", "meshes", "write"]
    .map((stage) => ({ stage, at: first(stage) }))
    .filter((x): x is { stage: string; at: number } => x.at !== undefined);
  const stages = Object.fromEntries(
    starts.map((x, i) => [x.stage, Number((((starts[i + 1]?.at ?? done.at) - x.at) / 1000).toFixed(2))]),
  );
  return { wall, pipeline: done.seconds, similarity: from && to ? (to - from) / 1000 : null, stages };
}

interface BrowserRun {
  /** Seconds from the drop to the first DVR frame of the dropped volume. */
  firstDvr: number;
  /** Seconds from the drop to the similarity map and its representatives. */
  similarity: number;
  /** The longest main-thread task between the drop and the first frame (null where Chromium does not say). */
  longestTaskMs: number | null;
}

/** Drops the file on /study with a catalogue data set open and waits for the page's marks. */
async function browserRun(page: Page, file: string): Promise<BrowserRun> {
  await skipTour(page);
  // Long tasks on the main thread while the pipeline runs (the page must never block for long).
  await page.addInitScript(() => {
    const w = window as unknown as { __vvLongTasks: { start: number; duration: number }[] };
    w.__vvLongTasks = [];
    try {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) w.__vvLongTasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: "longtask", buffered: true });
    } catch {
      // No long task timing in this browser: the column says "-".
    }
  });
  // What the server is still building when the page asks (503 with progress): said in the failure, if any.
  const busy: string[] = [];
  page.on("response", (r) => {
    if (r.status() === 503) busy.push(new URL(r.url()).pathname);
  });
  await page.goto("/study/fuel");
  try {
    await expect(page.locator(".vv-study")).toHaveAttribute("data-status", "ready", { timeout: 300_000 });
  } catch (err) {
    throw new Error(`/study/fuel did not get ready (503 from ${busy.join(", ") || "nothing"})`, { cause: err });
  }

  await page.getByLabel("Open your own volume").setInputFiles(file);
  const dropped = await mark(page, "vv:local:dropped");
  const similarityDone = await mark(page, "vv:local:similarity-done");
  const firstDvr = await mark(page, "vv:local:first-dvr-frame");
  await expect(page).toHaveURL(/\/study\/local:/);
  const longestTaskMs = await page.evaluate(
    ({ from, to }) => {
      const tasks = (window as unknown as { __vvLongTasks?: { start: number; duration: number }[] }).__vvLongTasks;
      if (!tasks) return null;
      return tasks.filter((t) => t.start >= from && t.start <= to).reduce((m, t) => Math.max(m, t.duration), 0);
    },
    { from: dropped, to: firstDvr },
  );
  return { firstDvr: (firstDvr - dropped) / 1000, similarity: (similarityDone - dropped) / 1000, longestTaskMs };
}

test.use({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });

test("a 256^3 uint8 volume opened in the browser, beside the server build", async ({ page, request }) => {
  test.setTimeout(1_800_000);
  const folder = mkdtempSync(join(tmpdir(), "vv-bench-local-"));
  try {
    const loadAtStart = loadavg()[0]!;
    const file = writeFootNrrd(folder);
    await prepareDatasets(request, ["fuel"]);
    let browser: BrowserRun | { failed: string };
    try {
      browser = await browserRun(page, file);
    } catch (err) {
      // The server's numbers are still worth having; the test fails below with the browser's reason.
      browser = { failed: err instanceof Error ? err.message.split("\n")[0]! : String(err) };
    }
    // The page is done with the volume before the server side starts: the two never share the CPU.
    await page.close();

    const server = process.env["SERVER"] === "off" ? null : await serverBuild(file, folder);
    const result = {
      measuredAt: new Date().toISOString(),
      volume: "foot 256x256x256 uint8, raw NRRD (16.8 MB)",
      // Timings on a shared machine move with its load: the 1-minute load average before and after.
      load: [loadAtStart, loadavg()[0]!],
      browser,
      server,
    };
    const out = resolve(repo, "test-results/bench/local-volume.json");
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, JSON.stringify(result, null, 1));
    console.log(
      `\n[local volume] ${formatTable(browser, server)}\n` +
        `server stages (s): ${server ? JSON.stringify(server.stages) : "-"}\n` +
        `load average ${result.load.map((l) => l.toFixed(1)).join(" -> ")} on ${cpus().length} cores\nwritten to ${out}`,
    );
    if ("failed" in browser) throw new Error(`the browser side failed: ${browser.failed}`);
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
});

function formatTable(browser: BrowserRun | { failed: string }, server: ServerBuild | null): string {
  const s = (v: number | null) => (v === null ? "-" : `${v.toFixed(2)} s`);
  const over = (v: number, target: number) => (v > target ? " (!)" : "");
  const b = "failed" in browser ? null : browser;
  const failed = "failed" in browser ? "failed" : "-";
  const rows = [
    ["measure", "browser (Chromium, SwiftShader)", "target", "server build (same voxels)"],
    [
      "drop -> first DVR frame",
      b ? `${s(b.firstDvr)}${over(b.firstDvr, TARGET.firstDvr)}` : failed,
      `<= ${TARGET.firstDvr} s`,
      "-",
    ],
    [
      "drop -> similarity map + representatives",
      b ? `${s(b.similarity)}${over(b.similarity, TARGET.similarity)}` : failed,
      `<= ${TARGET.similarity} s`,
      server ? `${s(server.similarity)} (similarity stage)` : "-",
    ],
    ["whole pipeline", "-", "-", server ? `${s(server.pipeline)} (${s(server.wall)} with node start)` : "-"],
    [
      "longest main-thread task",
      b ? (b.longestTaskMs === null ? "-" : `${Math.round(b.longestTaskMs)} ms`) : failed,
      "<= 50 ms",
      "-",
    ],
  ];
  const widths = rows[0]!.map((_, c) => Math.max(...rows.map((r) => r[c]!.length)));
  const fmt = (r: string[]) => `| ${r.map((v, c) => v.padEnd(widths[c]!)).join(" | ")} |`;
  return [
    "(!) = over the target",
    fmt(rows[0]!),
    `|${widths.map((w) => "-".repeat(w + 2)).join("|")}|`,
    ...rows.slice(1).map(fmt),
    ...("failed" in browser ? [`browser: ${browser.failed}`] : []),
  ].join("\n");
}
