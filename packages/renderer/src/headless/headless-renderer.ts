// Headless rendering for the CLI, the grader and the server-side image endpoint: one Chromium, one page holding
// one viewer, many renders. Calls are queued (a page renders one image at a time); the last volume and mesh stay
// uploaded, so rendering many parameter sets of one data set uploads it once.
import { chromium, type Browser, type Page } from "playwright-core";
import type { RenderParams } from "@volumevisual/quiz-schema";
import type { Volume } from "@volumevisual/volume";
import type { IsoMesh } from "../core/iso-mesh.ts";
import type { ShaderPatch } from "../shaders/patch.ts";
import type { ReferenceImage as PixelImage } from "../reference/dvr.ts";
import type { HarnessGlobal, HarnessInit, HeadlessMode } from "../../headless/protocol.ts";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "./chromium.ts";
import { HarnessData, openHarness } from "./harness.ts";
import { syntheticVolumeOffThread } from "./synthetic-volumes.ts";

export type RenderSource =
  | { volume: Volume; mesh?: IsoMesh }
  /** A catalogue id, or a built-in volume such as "synthetic:marschner-lobb?size=64". */
  | { datasetId: string; variable?: string };

export interface HeadlessRendererOptions {
  /** Default image size of one panel, in pixels ("both" is twice as wide). */
  width: number;
  height: number;
  /** Deterministic jitter seed; null (the default) is off, as grading needs. */
  jitterSeed?: number | null;
  skipEmptySpace?: boolean;
  volumeFormat?: "r32f" | "r16f";
  /** Off only to show what the opacity correction is for; default on. */
  opacityCorrection?: boolean;
  /** Changes to the shipped shaders, for the image tests' negative controls only (a known bug must fail them). */
  shaderPatches?: ShaderPatch[];
  /** Loads a catalogue data set; built-in "synthetic:" ids need none. */
  resolveDataset?: (id: string, variable?: string) => Promise<Volume>;
  /** Share a browser between renderers (the pool does); otherwise one is started and closed with this renderer. */
  browser?: Browser;
  /** Render in this page (tests pass Playwright's); the caller owns it and its console. */
  page?: Page;
  /** Longest a single render may take before the page is given up and replaced; default 120 s. */
  timeoutMs?: number;
}

export interface RenderCallOptions {
  width?: number;
  height?: number;
  /** Stops the render (the page is given up and replaced, as after a timeout); it rejects with code `aborted`. */
  signal?: AbortSignal;
}

export interface HeadlessRenderer {
  /** A PNG of the panel (or of both panels side by side, DVR left). */
  render(params: RenderParams, source: RenderSource, mode: HeadlessMode, options?: RenderCallOptions): Promise<Buffer>;
  /** The raw pixels of each panel, for comparisons (SSIM) without a PNG round trip. */
  renderImages(
    params: RenderParams,
    source: RenderSource,
    mode: HeadlessMode,
    options?: RenderCallOptions,
  ): Promise<PixelImage[]>;
  /** The page, for tests that need to reach into it. */
  readonly page: Page;
  close(): Promise<void>;
}

export class RenderError extends Error {
  override name = "RenderError";
  constructor(
    readonly code: "unknown_dataset" | "page_error" | "timeout" | "shader_error" | "volume" | "aborted",
    message: string,
    readonly detail?: unknown,
  ) {
    super(message);
  }
}

export async function launchRenderBrowser(): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
}

export async function createHeadlessRenderer(options: HeadlessRendererOptions): Promise<HeadlessRenderer> {
  const givenPage = options.page ?? null;
  const ownBrowser = !options.browser && !givenPage;
  const browser = givenPage ? null : (options.browser ?? (await launchRenderBrowser()));
  const timeoutMs = options.timeoutMs ?? 120_000;
  let page: Page;
  let data: HarnessData;
  let loadedVolume: unknown = null;
  let loadedMesh: unknown = null;
  let pageErrors: string[] = [];

  async function openPage() {
    data = new HarnessData();
    page = givenPage ?? (await browser!.newPage({ viewport: { width: 64, height: 64 }, deviceScaleFactor: 1 }));
    page.on("pageerror", (err) => pageErrors.push(err.message));
    page.on("console", (msg) => {
      if (msg.type() === "error") pageErrors.push(msg.text());
    });
    await openHarness(page, data);
    const init: HarnessInit = {
      width: options.width,
      height: options.height,
      jitterSeed: options.jitterSeed ?? null,
      skipEmptySpace: options.skipEmptySpace ?? true,
      opacityCorrection: options.opacityCorrection ?? true,
      ...(options.volumeFormat ? { volumeFormat: options.volumeFormat } : {}),
      ...(options.shaderPatches ? { shaderPatches: options.shaderPatches } : {}),
    };
    await page.evaluate((o) => (globalThis as unknown as HarnessGlobal).volumeVisualHarness.init(o), init);
    loadedVolume = null;
    loadedMesh = null;
  }
  await openPage();

  const resolveVolume = async (source: RenderSource): Promise<{ key: unknown; volume: Volume }> => {
    if ("volume" in source) return { key: source.volume, volume: source.volume };
    const key = `${source.datasetId}\u0000${source.variable ?? ""}`;
    if (key === loadedVolume) return { key, volume: null as unknown as Volume };
    const synthetic = syntheticVolumeOffThread(source.datasetId);
    if (synthetic) return { key, volume: await synthetic };
    if (!options.resolveDataset) throw new RenderError("unknown_dataset", `no data set "${source.datasetId}"`);
    return { key, volume: await options.resolveDataset(source.datasetId, source.variable) };
  };

  async function upload(source: RenderSource, params: RenderParams, mode: HeadlessMode) {
    const { key, volume } = await resolveVolume(source);
    if (key !== loadedVolume) {
      const bytes = Buffer.from(volume.data.buffer, volume.data.byteOffset, volume.data.byteLength);
      const url = data.add(bytes);
      try {
        await page.evaluate((meta) => (globalThis as unknown as HarnessGlobal).volumeVisualHarness.loadVolume(meta), {
          url,
          dims: volume.dims,
          spacing: volume.spacing,
          origin: volume.origin,
          type: volume.type,
          range: volume.range,
        });
      } finally {
        data.delete(url);
      }
      loadedVolume = key;
      loadedMesh = null;
    }
    if (mode === "dvr") return;
    const mesh = "volume" in source ? source.mesh : undefined;
    if (mesh) {
      if (loadedMesh === mesh) return;
      const body = Buffer.concat([
        Buffer.from(mesh.positions.buffer, mesh.positions.byteOffset, mesh.positions.byteLength),
        Buffer.from(mesh.normals.buffer, mesh.normals.byteOffset, mesh.normals.byteLength),
        Buffer.from(Uint32Array.from(mesh.indices).buffer),
      ]);
      const url = data.add(body);
      try {
        await page.evaluate((m) => (globalThis as unknown as HarnessGlobal).volumeVisualHarness.loadMesh(m), {
          url,
          vertexCount: mesh.positions.length / 3,
          indexCount: mesh.indices.length,
        });
      } finally {
        data.delete(url);
      }
      loadedMesh = mesh;
      return;
    }
    const isoKey = `${String(loadedVolume)}@${params.isovalue}`;
    if (loadedMesh === isoKey) return;
    await page.evaluate(
      (iso) => (globalThis as unknown as HarnessGlobal).volumeVisualHarness.extractIsosurface(iso),
      params.isovalue,
    );
    loadedMesh = isoKey;
  }

  let queue: Promise<unknown> = Promise.resolve();
  function serialized<T>(task: () => Promise<T>): Promise<T> {
    const run = queue.then(task, task);
    queue = run.catch(() => undefined);
    return run;
  }

  async function withTimeout<T>(work: Promise<T>, signal: AbortSignal | undefined): Promise<T> {
    let timer: NodeJS.Timeout | undefined;
    let onAbort: (() => void) | undefined;
    const timeout = new Promise<never>((_, reject) => {
      timer = setTimeout(
        () => reject(new RenderError("timeout", `rendering took longer than ${timeoutMs} ms`)),
        timeoutMs,
      );
      onAbort = () => reject(new RenderError("aborted", "the render was cancelled"));
      if (signal?.aborted) onAbort();
      else signal?.addEventListener("abort", onAbort, { once: true });
    });
    try {
      return await Promise.race([work, timeout]);
    } catch (err) {
      // The page may still be drawing what was given up: only a new page stops it.
      if (err instanceof RenderError && (err.code === "timeout" || err.code === "aborted") && !givenPage) {
        await page.close().catch(() => undefined);
        await openPage();
      }
      throw err;
    } finally {
      clearTimeout(timer);
      if (onAbort) signal?.removeEventListener("abort", onAbort);
    }
  }

  async function renderRaw(
    params: RenderParams,
    source: RenderSource,
    mode: HeadlessMode,
    call: RenderCallOptions,
    png: boolean,
  ) {
    pageErrors = [];
    try {
      return await withTimeout(
        (async () => {
          await upload(source, params, mode);
          const size = { width: call.width ?? options.width, height: call.height ?? options.height };
          return page.evaluate(
            ([p, m, o, s]) => (globalThis as unknown as HarnessGlobal).volumeVisualHarness.render(p, m, o, s),
            [params, mode, { rgba: !png, png }, size] as const,
          );
        })(),
        call.signal,
      );
    } catch (err) {
      if (err instanceof RenderError) throw err;
      const message = err instanceof Error ? err.message : String(err);
      const shader = /ShaderCompileError|failed to compile/.test(message);
      throw new RenderError(shader ? "shader_error" : "page_error", message.split("\n")[0] ?? message, {
        pageErrors,
      });
    }
  }

  return {
    get page() {
      return page;
    },
    render(params, source, mode, call = {}) {
      return serialized(async () => {
        const result = await renderRaw(params, source, mode, call, true);
        return Buffer.from(result.png!.slice(result.png!.indexOf(",") + 1), "base64");
      });
    },
    renderImages(params, source, mode, call = {}) {
      return serialized(async () => {
        const result = await renderRaw(params, source, mode, call, false);
        return result.panels.map((p) => ({
          width: p.width,
          height: p.height,
          pixels: new Uint8ClampedArray(Buffer.from(p.rgba!, "base64")),
        }));
      });
    },
    async close() {
      await queue.catch(() => undefined);
      if (givenPage) return;
      await page.close().catch(() => undefined);
      if (ownBrowser) await browser!.close();
    },
  };
}
