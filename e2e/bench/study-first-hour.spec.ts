// The waits a student meets on /study, per study data set, in headless Chromium on SwiftShader: opening /study/<id>
// to its first DVR frame and first IR frame, switching to it from another data set (IR), and a step to a
// neighbouring representative isovalue (IR), with the bytes on the wire (meshes, volume). The times come from the
// app's own marks where the frames are drawn (apps/web/src/study/layout/frame-marks.ts). A bench, not a test:
// nothing here gates CI on time. Every data set is built before the first timing (a warm server).
//   npm run bench -- study-first-hour                      all study data sets
//   DATASETS=fuel,engine npm run bench -- study-first-hour only these
//   BEFORE=e2e/bench/study-first-hour.before.json ...     prints those numbers beside this run's
//   COARSE=off ...                                         hides the meshes' coarse levels from the page (full meshes
//                                                          only, as before them), for a comparison in the same minutes
// Writes test-results/bench/study-first-hour.json (this run's numbers, the form BEFORE reads).
import { appendFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import type { Page } from "@playwright/test";
import { expect, test } from "../fixtures.ts";
import { prepareDatasets, skipTour } from "../tests/study/study-page.ts";

const repo = resolve(dirname(fileURLToPath(import.meta.url)), "../..");
const catalogue = resolve(repo, "datasets/catalogue");
const STUDY: string[] = readdirSync(catalogue)
  .filter((f) => f.endsWith(".json"))
  .map((f) => JSON.parse(readFileSync(resolve(catalogue, f), "utf8")) as { id: string; set?: string })
  .filter((e) => e.set === "study")
  .map((e) => e.id)
  .sort();
const only = process.env["DATASETS"]?.split(",").filter(Boolean);
const DATASETS = only ? STUDY.filter((id) => only.includes(id)) : STUDY;

/** Seconds, from the issue this bench measures against. */
const TARGET = { dvr: 2, ir: 3, switchIr: 3, stepIr: 1 };

interface Row {
  dataset: string;
  dvr: number | null;
  ir: number | null;
  switchIr: number | null;
  stepIr: number | null;
  /** The same waits until the full mesh is drawn (the first IR frame may be a coarse level: frame-marks.ts). */
  irFull?: number | null;
  switchIrFull?: number | null;
  stepIrFull?: number | null;
  /** Where the first full mesh's time went, seconds: request to last byte, decoding in the worker, then to its frame. */
  profile?: { requested: number; bytes: number; decode: number; toFrame: number } | null;
  meshBytes: number;
  volumeBytes: number;
}

test.use({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });

const MARK_TIMEOUT = 120_000;

/**
 * The start time (ms on the page's clock) of the first mark `name` for `dataset` after `after`; with `level`, the
 * first of that level of detail only.
 */
async function markAfter(page: Page, name: string, dataset: string, after: number, level?: string): Promise<number> {
  const handle = await page.waitForFunction(
    ({ name, dataset, after, level }) => {
      const hit = performance.getEntriesByName(name, "mark").find((m) => {
        const d = (m as PerformanceMark).detail as { dataset?: string; level?: string } | null;
        return m.startTime > after && d?.dataset === dataset && (level === null || d?.level === level);
      });
      return hit ? hit.startTime : null;
    },
    { name, dataset, after, level: level ?? null },
    { timeout: MARK_TIMEOUT, polling: 50 },
  );
  return (await handle.jsonValue()) as number;
}

/** The data set listings without their representatives' `coarse` levels: the page then fetches full meshes only. */
async function hideCoarseLevels(page: Page): Promise<void> {
  await page.route(/\/api\/datasets(\/[^/]+)?$/, async (route) => {
    const res = await route.fetch();
    const body = (await res.json()) as unknown;
    const strip = (v: unknown): unknown =>
      Array.isArray(v)
        ? v.map(strip)
        : v && typeof v === "object"
          ? Object.fromEntries(
              Object.entries(v)
                .filter(([k]) => k !== "coarse")
                .map(([k, x]) => [k, strip(x)]),
            )
          : v;
    await route.fulfill({ response: res, json: strip(body) });
  });
}

const now = (page: Page) => page.evaluate(() => performance.now());

/**
 * Bytes on the wire (body as transferred, after HTTP compression) for opening this data set: its volume, and the
 * mesh of the first isosurface shown. A mesh the page fetched itself is in its resource timing; one the mesh worker
 * fetched is not (a worker has its own timeline), so it is the listing's `bytes` (served as stored, gzip).
 */
async function wireBytes(page: Page, dataset: string): Promise<{ mesh: number; volume: number }> {
  return page.evaluate(async (dataset) => {
    let mesh = 0;
    let volume = 0;
    for (const e of performance.getEntriesByType("resource") as PerformanceResourceTiming[]) {
      if (!e.name.includes(`/api/datasets/${dataset}/`)) continue;
      if (/\/meshes\/\d+/.test(e.name)) mesh += e.encodedBodySize;
      else if (e.name.endsWith("/volume")) volume += e.encodedBodySize;
    }
    const first = performance
      .getEntriesByName("vv:study:ir-frame", "mark")
      .map(
        (m) => (m as PerformanceMark).detail as { dataset: string; variable: string; isovalue: number; source: string },
      )
      .find((d) => d.dataset === dataset);
    if (mesh === 0 && first?.source === "prebuilt") {
      const view = (await (await fetch(`/api/datasets/${dataset}`)).json()) as {
        variables: { id: string; build: { representatives?: { isovalue: number; bytes: number }[] } }[];
      };
      const reps = view.variables.find((v) => v.id === first.variable)?.build.representatives ?? [];
      mesh = reps.find((r) => r.isovalue === first.isovalue)?.bytes ?? 0;
    }
    return { mesh, volume };
  }, dataset);
}

/**
 * The first full mesh's request, bytes and decoding (the mesh worker's measures, data/mesh-client.ts) and the time
 * from its decoding to the frame that drew it (hand-over, upload, draw), in seconds.
 */
async function meshProfile(page: Page, frame: number): Promise<NonNullable<Row["profile"]> | null> {
  return page.evaluate((frame) => {
    const last = (name: string) =>
      performance
        .getEntriesByName(name, "measure")
        .filter((m) => m.startTime + m.duration <= frame + 1)
        .filter((m) => !((m as PerformanceMeasure).detail as { url: string }).url.endsWith("/coarse"))
        .pop();
    const bytes = last("vv:study:mesh-bytes");
    const decode = last("vv:study:mesh-decode");
    if (!bytes || !decode) return null;
    const s = (ms: number) => Math.round(ms) / 1000;
    return {
      requested: s(bytes.startTime),
      bytes: s(bytes.duration),
      decode: s(decode.duration),
      toFrame: s(frame - (decode.startTime + decode.duration)),
    };
  }, frame);
}

const seconds = (ms: number | null) => (ms === null ? null : Math.round(ms) / 1000);
const rows: Row[] = [];

test.describe.configure({ mode: "serial" });

test.beforeAll(async ({ request }) => {
  test.setTimeout(1_800_000);
  await prepareDatasets(request, DATASETS);
});

for (const [i, id] of DATASETS.entries()) {
  test(`study data set ${id}`, async ({ browser }) => {
    test.setTimeout(600_000);
    // A fresh context: nothing of this data set in the HTTP cache or the page's memory.
    const context = await browser.newContext();
    const page = await context.newPage();
    if (process.env["COARSE"] === "off") await hideCoarseLevels(page);
    await skipTour(page);
    page.setDefaultTimeout(MARK_TIMEOUT);
    const row: Row = { dataset: id, dvr: null, ir: null, switchIr: null, stepIr: null, meshBytes: 0, volumeBytes: 0 };

    await page.goto(`/study/${id}`);
    row.dvr = seconds(await markAfter(page, "vv:study:dvr-frame", id, 0));
    row.ir = seconds(await markAfter(page, "vv:study:ir-frame", id, 0));
    const irFull = await markAfter(page, "vv:study:ir-frame", id, 0, "full");
    row.irFull = seconds(irFull);
    row.profile = await meshProfile(page, irFull);
    await expect(page.locator(".vv-study")).toHaveAttribute("data-status", "ready", { timeout: MARK_TIMEOUT });

    // What opening it cost on the wire (the step below fetches another mesh).
    const bytes = await wireBytes(page, id);
    row.meshBytes = bytes.mesh;
    row.volumeBytes = bytes.volume;

    // A step to the neighbouring representative (the next marker on the similarity map's diagonal).
    const markers = page.locator(".vv-simmap__marker");
    await expect(markers.first()).toBeEnabled();
    const count = await markers.count();
    const currentIndex = await markers.evaluateAll((els) =>
      els.findIndex((e) => e.getAttribute("aria-pressed") === "true"),
    );
    if (count > 1) {
      const next = currentIndex >= 0 && currentIndex + 1 < count ? currentIndex + 1 : Math.max(0, currentIndex - 1);
      // The markers may overlap on the map: press the button from the keyboard rather than by a click.
      await markers.nth(next).focus();
      const t0 = await now(page);
      await page.keyboard.press("Enter");
      row.stepIr = seconds((await markAfter(page, "vv:study:ir-frame", id, t0)) - t0);
      row.stepIrFull = seconds((await markAfter(page, "vv:study:ir-frame", id, t0, "full")) - t0);
    }
    // Switching from this data set to the next one in the list (the last goes to the first).
    const to = DATASETS[(i + 1) % DATASETS.length]!;
    let switched: number | null = null;
    if (to !== id) {
      const menu = page.getByRole("combobox", { name: "Data set" });
      const t0 = await now(page);
      await menu.selectOption(to);
      const ir = (await markAfter(page, "vv:study:ir-frame", to, t0)) - t0;
      switched = seconds(ir);
      const irFull = seconds((await markAfter(page, "vv:study:ir-frame", to, t0, "full")) - t0);
      const target = rows.find((r) => r.dataset === to);
      // Recorded on the data set switched to; the first data set's switch arrives with the last test.
      if (target) {
        target.switchIr = seconds(ir);
        target.switchIrFull = irFull;
      } else pendingSwitch.set(to, { ir: seconds(ir), full: irFull });
    }
    row.switchIr ??= pendingSwitch.get(id)?.ir ?? null;
    row.switchIrFull ??= pendingSwitch.get(id)?.full ?? null;
    rows.push(row);
    // Each data set's numbers as soon as they are in, so a run cut short still says what it measured.
    const partial = resolve(repo, "test-results/bench/study-first-hour.partial.jsonl");
    mkdirSync(dirname(partial), { recursive: true });
    appendFileSync(
      partial,
      `${JSON.stringify({ ...row, switchedTo: to === id ? null : { dataset: to, ir: switched } })}\n`,
    );
    await context.close();
  });
}

const pendingSwitch = new Map<string, { ir: number | null; full: number | null }>();

test.afterAll(() => {
  for (const [id, s] of pendingSwitch) {
    const r = rows.find((x) => x.dataset === id);
    if (r && r.switchIr === null) r.switchIr = s.ir;
    if (r && (r.switchIrFull ?? null) === null) r.switchIrFull = s.full;
  }
  const out = resolve(repo, "test-results/bench/study-first-hour.json");
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, JSON.stringify({ measuredAt: new Date().toISOString(), rows }, null, 1));
  const beforeFile = process.env["BEFORE"];
  const before: Row[] = beforeFile
    ? (JSON.parse(readFileSync(resolve(repo, beforeFile), "utf8")) as { rows: Row[] }).rows
    : [];
  console.log(`\n[study first hour] ${formatTable(rows, before)}\n${formatProfile(rows)}\nwritten to ${out}`);
});

function formatProfile(rows: Row[]): string {
  const f = (v: number | null | undefined) => (v === null || v === undefined ? "-" : v.toFixed(2));
  const lines = rows.map((r) => {
    const p = r.profile;
    const full = `IR full ${f(r.irFull)}, switch full ${f(r.switchIrFull)}, step full ${f(r.stepIrFull)}`;
    const where = p
      ? `first full mesh requested at ${f(p.requested)}, bytes ${f(p.bytes)}, decode ${f(p.decode)}, ` +
        `to its frame ${f(p.toFrame)}`
      : "no prebuilt mesh measured";
    return `  ${r.dataset}: ${full}; ${where}`;
  });
  return ["Full meshes (s):", ...lines].join("\n");
}

function formatTable(after: Row[], before: Row[]): string {
  const f = (v: number | null | undefined) => (v === null || v === undefined ? "-" : v.toFixed(2));
  const mb = (v: number | undefined) => (v === undefined ? "-" : (v / 1e6).toFixed(2));
  const cell = (b: number | null | undefined, a: number | null, target: number) =>
    `${before.length ? `${f(b)} -> ` : ""}${f(a)}${a !== null && a > target ? " (!)" : ""}`;
  const header = [
    "data set",
    `open DVR s (<= ${TARGET.dvr})`,
    `open IR s (<= ${TARGET.ir})`,
    `switch IR s (<= ${TARGET.switchIr})`,
    `step IR s (<= ${TARGET.stepIr})`,
    "mesh MB on the wire",
    "volume MB",
  ];
  const lines = after.map((a) => {
    const b = before.find((x) => x.dataset === a.dataset);
    return [
      a.dataset,
      cell(b?.dvr, a.dvr, TARGET.dvr),
      cell(b?.ir, a.ir, TARGET.ir),
      cell(b?.switchIr, a.switchIr, TARGET.switchIr),
      cell(b?.stepIr, a.stepIr, TARGET.stepIr),
      `${before.length ? `${mb(b?.meshBytes)} -> ` : ""}${mb(a.meshBytes)}`,
      mb(a.volumeBytes),
    ];
  });
  const table = [header, ...lines];
  const widths = header.map((_, c) => Math.max(...table.map((r) => r[c]!.length)));
  const fmt = (r: string[]) => `| ${r.map((v, c) => v.padEnd(widths[c]!)).join(" | ")} |`;
  return [
    "(!) = over the target",
    fmt(header),
    `|${widths.map((w) => "-".repeat(w + 2)).join("|")}|`,
    ...lines.map(fmt),
  ].join("\n");
}
