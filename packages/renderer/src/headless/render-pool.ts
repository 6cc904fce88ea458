// A bounded pool of headless renderers on one Chromium, for servers (the image endpoint, the grading worker):
// at most `pages` renders at once, at most `maxQueue` waiting (beyond that render() rejects with `busy` at once, so
// a flood of requests cannot pile up), the browser started on first use and closed after `idleMs` without work.
// A call's AbortSignal (its client went away) takes it out of the queue, or stops it mid-render.
import type { Browser } from "playwright-core";
import type { Volume } from "@volumevisual/volume";
import {
  RenderError,
  createHeadlessRenderer,
  launchRenderBrowser,
  type HeadlessRenderer,
} from "./headless-renderer.ts";

export interface RenderPoolOptions {
  /** Pages rendering at the same time; default 1 (SwiftShader uses every core for one image). */
  pages?: number;
  /** Requests allowed to wait; default 8. */
  maxQueue?: number;
  /** Close the browser after this long without renders; default 60 s. */
  idleMs?: number;
  width?: number;
  height?: number;
  resolveDataset?: (id: string, variable?: string) => Promise<Volume>;
  timeoutMs?: number;
}

export class RenderBusyError extends Error {
  override name = "RenderBusyError";
  readonly code = "busy";
}

/** A headless renderer's calls (`renderImages` gives the grader raw pixels for SSIM), queued over a few browsers. */
export interface RenderPool extends Pick<HeadlessRenderer, "render" | "renderImages" | "close"> {
  /** Renders running and waiting now. */
  readonly load: { running: number; waiting: number };
}

export function createRenderPool(options: RenderPoolOptions = {}): RenderPool {
  const pages = Math.max(1, options.pages ?? 1);
  const maxQueue = Math.max(0, options.maxQueue ?? 8);
  const idleMs = options.idleMs ?? 60_000;
  let browser: Promise<Browser> | null = null;
  const idle: HeadlessRenderer[] = [];
  let running = 0;
  const waiting: { resume: () => void }[] = [];
  let idleTimer: NodeJS.Timeout | null = null;
  let closed = false;

  async function acquire(): Promise<HeadlessRenderer> {
    const free = idle.pop();
    if (free) return free;
    try {
      browser ??= launchRenderBrowser();
      return await createHeadlessRenderer({
        browser: await browser,
        width: options.width ?? 512,
        height: options.height ?? 512,
        ...(options.resolveDataset ? { resolveDataset: options.resolveDataset } : {}),
        ...(options.timeoutMs ? { timeoutMs: options.timeoutMs } : {}),
      });
    } catch (err) {
      browser = null;
      throw err;
    }
  }

  async function shutDown() {
    const renderers = idle.splice(0);
    await Promise.all(renderers.map((r) => r.close()));
    const b = browser;
    browser = null;
    if (b) await (await b).close().catch(() => undefined);
  }

  function scheduleIdleClose() {
    if (idleTimer) clearTimeout(idleTimer);
    idleTimer = null;
    if (running === 0 && waiting.length === 0) {
      idleTimer = setTimeout(() => void shutDown(), idleMs);
      idleTimer.unref();
    }
  }

  async function withRenderer<T>(
    work: (renderer: HeadlessRenderer) => Promise<T>,
    signal: AbortSignal | undefined,
  ): Promise<T> {
    if (closed) throw new RenderError("page_error", "the render pool is closed");
    if (signal?.aborted) throw new RenderError("aborted", "the render was cancelled before it started");
    if (running >= pages) {
      if (waiting.length >= maxQueue) throw new RenderBusyError("the renderer is busy; try again in a few seconds");
      // A finishing render hands its slot over (running stays counted), so no newcomer can overtake.
      await new Promise<void>((resolve, reject) => {
        const onAbort = () => {
          waiting.splice(waiting.indexOf(waiter), 1);
          reject(new RenderError("aborted", "the render was cancelled while it waited for its turn"));
        };
        const waiter = {
          resume: () => {
            signal?.removeEventListener("abort", onAbort);
            resolve();
          },
        };
        signal?.addEventListener("abort", onAbort, { once: true });
        waiting.push(waiter);
      });
    } else {
      running++;
    }
    if (idleTimer) clearTimeout(idleTimer);
    let renderer: HeadlessRenderer | null = null;
    try {
      renderer = await acquire();
      return await work(renderer);
    } finally {
      if (renderer) idle.push(renderer);
      const next = waiting.shift();
      if (next) next.resume();
      else running--;
      scheduleIdleClose();
    }
  }

  return {
    get load() {
      return { running, waiting: waiting.length };
    },
    render(params, source, mode, call) {
      return withRenderer((r) => r.render(params, source, mode, call), call?.signal);
    },
    renderImages(params, source, mode, call) {
      return withRenderer((r) => r.renderImages(params, source, mode, call), call?.signal);
    },
    async close() {
      closed = true;
      if (idleTimer) clearTimeout(idleTimer);
      await shutDown();
    },
  };
}
