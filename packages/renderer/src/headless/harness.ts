// Node side of the headless harness: builds the page when it is missing or stale, serves it and the data from a
// made-up origin through Playwright's routing (no server, no port), and waits until the page is ready.
import { spawnSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import type { Page } from "playwright-core";
import { HARNESS_ORIGIN, type HarnessGlobal } from "../../headless/protocol.ts";
import { harnessSourceHash } from "../../headless/source-hash.ts";

const headlessDir = fileURLToPath(new URL("../../headless/", import.meta.url));
const distDir = join(headlessDir, "dist");
const repoRoot = fileURLToPath(new URL("../../../../", import.meta.url));

const TYPES: Record<string, string> = {
  ".html": "text/html",
  ".js": "text/javascript",
  ".map": "application/json",
  ".css": "text/css",
};

/** Builds headless/dist when it is missing or was built from other sources. Returns whether it built. */
export function ensureHarnessBuilt(log: (line: string) => void = (l) => process.stderr.write(`${l}\n`)): boolean {
  const stamp = join(distDir, "source-hash.txt");
  const current = harnessSourceHash();
  if (existsSync(stamp) && readFileSync(stamp, "utf8") === current) return false;
  log("[renderer] building the headless harness page (its sources changed)...");
  const vite = join(repoRoot, "node_modules", "vite", "bin", "vite.js");
  const result = spawnSync(process.execPath, [vite, "build", "--config", join(headlessDir, "vite.config.ts")], {
    cwd: repoRoot,
    stdio: ["ignore", "inherit", "inherit"],
  });
  if (result.status === 0) return true;
  // Several processes (grading workers started together) may find the sources changed at once; Vite lets one
  // build and refuses the others, which then wait for that build's stamp.
  const until = Date.now() + 180_000;
  while (Date.now() < until) {
    if (existsSync(stamp) && readFileSync(stamp, "utf8") === current) return false;
    Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 500);
  }
  throw new Error(`building the headless harness failed (exit ${result.status})`);
}

/** Bodies the page may fetch under HARNESS_ORIGIN/data/, by key. */
export class HarnessData {
  private readonly bodies = new Map<string, Buffer>();
  private next = 0;

  add(body: Buffer | Uint8Array): string {
    const key = `/data/${++this.next}`;
    this.bodies.set(key, Buffer.isBuffer(body) ? body : Buffer.from(body.buffer, body.byteOffset, body.byteLength));
    return key;
  }

  get(key: string): Buffer | undefined {
    return this.bodies.get(key);
  }

  delete(key: string): void {
    this.bodies.delete(key);
  }
}

/** Serves the harness and `data` to the page, opens it, and resolves once window.volumeVisualHarness exists. */
export async function openHarness(page: Page, data: HarnessData): Promise<void> {
  ensureHarnessBuilt();
  await page.route(`${HARNESS_ORIGIN}/**`, async (route) => {
    const url = new URL(route.request().url());
    if (url.pathname.startsWith("/data/")) {
      const body = data.get(url.pathname);
      await (body
        ? route.fulfill({ status: 200, body, contentType: "application/octet-stream" })
        : route.fulfill({ status: 404, body: "no such data" }));
      return;
    }
    const path = normalize(join(distDir, url.pathname === "/" ? "index.html" : url.pathname));
    if (!path.startsWith(distDir) || !existsSync(path)) {
      await route.fulfill({ status: 404, body: "not found" });
      return;
    }
    await route.fulfill({
      status: 200,
      body: readFileSync(path),
      contentType: TYPES[extname(path)] ?? "application/octet-stream",
    });
  });
  await page.goto(`${HARNESS_ORIGIN}/index.html`);
  await page.waitForFunction(() => (globalThis as unknown as Partial<HarnessGlobal>).volumeVisualHarness !== undefined);
}
