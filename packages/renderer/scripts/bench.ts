// npm run bench -- renderer: frame time at 512x512 in headless Chromium (SwiftShader) for several volumes and
// sampling rates, shaded and unshaded, beside vtk.js's volume mapper drawing the same volume, transfer function,
// view and sample distance in the same browser, with the ratio (packages/renderer/README.md, "Benchmark").
// Benchmarks never gate CI.
// Writes .cache/bench-results.json beside the table.
import { spawnSync } from "node:child_process";
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { datasetRenderParams, defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import { chromium } from "playwright-core";
import { BENCH_ORIGIN, type BenchCase, type BenchGlobal, type BenchVolume } from "../bench/protocol.ts";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "../src/headless/chromium.ts";
import { loadCatalogueEntry, loadCatalogueVolume } from "../src/headless/catalogue.ts";
import { compareImages } from "../src/image/ssim.ts";
import { syntheticVolume } from "../src/synthetic/volumes.ts";

const packageDir = fileURLToPath(new URL("../", import.meta.url));
const repoRoot = join(packageDir, "../../");
/** The shipped catalogue: a benchmark of this repository measures this repository's data. */
const datasetsRoot = join(repoRoot, "datasets");
const dist = join(packageDir, ".cache", "bench");
const SIZE = 512;
const FRAMES = Number(process.env["BENCH_FRAMES"] ?? 3);
/** BENCH_ONLY=regex picks cases by "volume rate shading", e.g. "128.* 1 unshaded". */
const ONLY = process.env["BENCH_ONLY"] ? new RegExp(process.env["BENCH_ONLY"]) : null;
const SKIP_VTK = process.env["BENCH_SKIP_VTK"] === "1";

type TfName = "band" | "ramp" | "catalogue";

interface Scene {
  name: string;
  volume: () => Promise<Volume>;
  /** [transfer function, sampling rate] pairs. */
  cases: [TfName, number][];
  catalogueId?: string;
}

const SCENES: Scene[] = [
  {
    name: "Marschner-Lobb 64³ float32",
    volume: () => Promise.resolve(syntheticVolume("marschner-lobb", { size: 64 })),
    cases: [
      ["band", 1],
      ["band", 2],
    ],
  },
  {
    name: "Marschner-Lobb 128³ float32",
    volume: () => Promise.resolve(syntheticVolume("marschner-lobb", { size: 128 })),
    cases: [
      ["band", 0.5],
      ["band", 1],
      ["band", 2],
      ["ramp", 1],
    ],
  },
  {
    name: "Foot 256³ uint8 (catalogue)",
    catalogueId: "foot",
    volume: () => loadCatalogueVolume(datasetsRoot, "foot"),
    cases: [
      ["catalogue", 1],
      ["catalogue", 2],
    ],
  },
];

/** "band": a thin shell around the middle value (isosurface-like); "ramp": most of the range visible. */
const TRANSFER: Record<Exclude<TfName, "catalogue">, RenderParams["transferFunction"]> = {
  band: {
    colorNodes: [
      { value: 0.3, color: "#1b9e77" },
      { value: 0.5, color: "#f0f0f0" },
      { value: 0.7, color: "#d95f02" },
    ],
    opacityNodes: [
      { value: 0.4, opacity: 0 },
      { value: 0.5, opacity: 0.5 },
      { value: 0.6, opacity: 0 },
    ],
  },
  ramp: {
    colorNodes: [
      { value: 0, color: "#2c7bb6" },
      { value: 0.5, color: "#ffffbf" },
      { value: 1, color: "#d7191c" },
    ],
    opacityNodes: [
      { value: 0.3, opacity: 0 },
      { value: 0.5, opacity: 0.15 },
      { value: 0.7, opacity: 0 },
      { value: 0.85, opacity: 0.4 },
    ],
  },
};

async function paramsFor(scene: Scene, volume: Volume, tf: TfName, samplingRate: number, shaded: boolean) {
  const base = defaultRenderParams({ dataset: { id: "bench" }, valueRange: volume.range });
  const transferFunction =
    tf === "catalogue"
      ? datasetRenderParams(await loadCatalogueEntry(datasetsRoot, scene.catalogueId!)).transferFunction
      : TRANSFER[tf];
  const params: RenderParams = {
    ...base,
    background: "#000000",
    samplingRate,
    transferFunction,
    lighting: { ...base.lighting, enabled: shaded },
    view: { rotation: [0.25, 0.3, 0.05, 0.92], translateX: 0, translateY: 0, scale: 1, projection: "perspective" },
  };
  return params;
}

/** CPU time of the browser's GPU process (SwiftShader renders there), in ms: robust to other load on the machine. */
function gpuCpuMs(): number {
  const ppid = (pid: string) => Number(readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1]!.split(" ")[1]);
  let total = 0;
  for (const d of readdirSync("/proc")) {
    if (!/^\d+$/.test(d)) continue;
    try {
      if (!readFileSync(`/proc/${d}/cmdline`, "utf8").includes("--type=gpu-process")) continue;
      let p = ppid(d);
      for (let i = 0; i < 8 && p > 1 && p !== process.pid; i++) p = ppid(String(p));
      if (p !== process.pid) continue;
      const f = readFileSync(`/proc/${d}/stat`, "utf8").split(") ")[1]!.split(" ");
      total += (Number(f[11]) + Number(f[12])) * 10;
    } catch {
      // the process ended
    }
  }
  return total;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

const HEAVY_LOCK = "/tmp/vv-heavy.lock";

/** Whether a process above this one already holds the machine's heavy-work lock (flock HEAVY_LOCK ...). */
function underHeavyLock(): boolean {
  let pid = process.ppid;
  for (let i = 0; i < 12 && pid > 1; i++) {
    try {
      const cmd = readFileSync(`/proc/${pid}/cmdline`, "utf8").split("\0");
      if (/(^|\/)flock$/.test(cmd[0] ?? "") && cmd.includes(HEAVY_LOCK)) return true;
      pid = Number(readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1]!.split(" ")[1]);
    } catch {
      return false;
    }
  }
  return false;
}

async function main() {
  // Timings collide with other heavy work on a shared machine: run under its lock, unless a caller took it already
  // (taking it twice would wait forever).
  if (!underHeavyLock()) {
    const args = [HEAVY_LOCK, process.execPath, ...process.execArgv, ...process.argv.slice(1)];
    const locked = spawnSync("flock", args, { stdio: "inherit" });
    process.exit(locked.status ?? 1);
  }
  process.stdout.write("building the benchmark page...\n");
  const built = spawnSync(
    process.execPath,
    [join(repoRoot, "node_modules/vite/bin/vite.js"), "build", "--config", join(packageDir, "bench/vite.config.ts")],
    { cwd: repoRoot, stdio: "inherit" },
  );
  if (built.status !== 0) throw new Error("building the benchmark page failed");

  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1100, height: 600 }, deviceScaleFactor: 1 });
  const bodies = new Map<string, Buffer>();
  await page.route(`${BENCH_ORIGIN}/**`, async (route) => {
    const { pathname } = new URL(route.request().url());
    const body = bodies.get(pathname);
    if (body) return route.fulfill({ body, contentType: "application/octet-stream" });
    const path = normalize(join(dist, pathname === "/" ? "index.html" : pathname));
    const type = { ".html": "text/html", ".js": "text/javascript" }[extname(path)] ?? "application/octet-stream";
    return path.startsWith(dist) ? route.fulfill({ body: readFileSync(path), contentType: type }) : route.abort();
  });
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(`${BENCH_ORIGIN}/index.html`);
  await page.waitForFunction(() => document.title === "ready");

  const gpu = await page.evaluate(() => {
    const gl = document.createElement("canvas").getContext("webgl2");
    const info = gl?.getExtension("WEBGL_debug_renderer_info");
    return info && gl ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "unknown";
  });
  process.stdout.write(`\n${SIZE}x${SIZE}, median of ${FRAMES} frames after one warm-up, ${gpu}\n\n`);
  const header =
    "| Volume | Transfer function | Rate | Shading | Ours (ms) | vtk.js 37 (ms) | vtk.js / ours | CPU ratio | SSIM ours vs vtk.js |";
  process.stdout.write(`${header}\n|---|---|---|---|---|---|---|---|---|\n`);
  const rows: Record<string, unknown>[] = [];
  for (const scene of SCENES) {
    let volume: Volume;
    try {
      volume = await scene.volume();
    } catch (err) {
      process.stdout.write(
        `| ${scene.name} | (not available: ${err instanceof Error ? err.message : String(err)}) |\n`,
      );
      continue;
    }
    const url = `/volume/${rows.length}`;
    bodies.clear();
    bodies.set(url, Buffer.from(volume.data.buffer, volume.data.byteOffset, volume.data.byteLength));
    const meta: BenchVolume = {
      url,
      dims: volume.dims,
      spacing: volume.spacing,
      type: volume.type,
      range: volume.range,
    };
    for (const [tf, rate] of scene.cases) {
      for (const shaded of [false, true]) {
        if (ONLY && !ONLY.test(`${scene.name} ${tf} ${rate} ${shaded ? "shaded" : "unshaded"}`)) continue;
        const c: BenchCase = { params: await paramsFor(scene, volume, tf, rate, shaded), size: SIZE, frames: FRAMES };
        let cpu = gpuCpuMs();
        const ours = await page.evaluate(
          ([m, k]) => (globalThis as unknown as BenchGlobal).volumeVisualBench.ours(m, k),
          [meta, c] as const,
        );
        const oursCpu = gpuCpuMs() - cpu;
        cpu = gpuCpuMs();
        const vtk = SKIP_VTK
          ? null
          : await page.evaluate(([m, k]) => (globalThis as unknown as BenchGlobal).volumeVisualBench.vtk(m, k), [
              meta,
              c,
            ] as const);
        const vtkCpu = gpuCpuMs() - cpu;
        const o = median(ours.frames);
        const v = vtk ? median(vtk.frames) : NaN;
        const image = (b64: string) => ({ width: SIZE, height: SIZE, pixels: Buffer.from(b64, "base64") });
        const ssim = vtk ? compareImages(image(ours.rgba), image(vtk.rgba)).ssim : NaN;
        const row = {
          volume: scene.name,
          tf,
          rate,
          shaded,
          oursMs: o,
          vtkMs: v,
          ratio: v / o,
          cpuRatio: vtkCpu / oursCpu,
          ssim,
        };
        rows.push(row);
        process.stdout.write(
          `| ${scene.name} | ${tf} | ${rate} | ${shaded ? "shaded" : "unshaded"} | ${o.toFixed(0)} | ${v.toFixed(0)} | ${(v / o).toFixed(1)}x | ${(vtkCpu / oursCpu).toFixed(1)}x | ${ssim.toFixed(3)} |\n`,
        );
      }
    }
  }
  await browser.close();
  if (errors.length) process.stdout.write(`\npage errors:\n${errors.join("\n")}\n`);
  mkdirSync(join(packageDir, ".cache"), { recursive: true });
  writeFileSync(join(packageDir, ".cache", "bench-results.json"), JSON.stringify({ size: SIZE, gpu, rows }, null, 2));
  process.stdout.write(
    "\nSame volume, transfer function (opacity per half voxel = vtk.js's unit distance), view and sample distance,\n" +
      "so the unshaded images agree (SSIM column; shaded ones differ by lighting model). Each frame is timed until a\n" +
      "pixel read back returns; the CPU ratio compares the GPU process's CPU time (robust when the machine is shared).\n" +
      "Targets: 2x unshaded, 5x shaded.\n",
  );
}

main().catch((err: unknown) => {
  console.error(err);
  process.exit(1);
});
