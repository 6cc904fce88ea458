// Rendered quiz images on disk, content-addressed: DATA_DIR/quiz-images/<hash, 2>/<hash>.png, the hash being
// everything that decides the pixels (image-spec.ts imageHash), so a question unchanged by a new quiz version, or
// shown by two quizzes, is rendered once, and a changed one gets a file of its own. Files are written atomically
// (a temporary file renamed into place), so a crash leaves no half image and several API processes sharing DATA_DIR
// agree. One render at a time per process goes to the headless renderer (a page of quiz images must not fill the
// render pool's queue); concurrent requests for the same image share one render.
//
// Two kinds of work wait for that one render: a person's request (`get`), and images rendered ahead when a quiz is
// installed or published (`prepare`, quiz/images/prepare-images.ts). A person always goes first, and asking for an
// image that is waiting to be prepared moves it to the front.
import { randomUUID } from "node:crypto";
import { access, mkdir, readFile, rename, rm, writeFile } from "node:fs/promises";
import { join } from "node:path";
import type { RenderMode, RenderParams } from "@volumevisual/quiz-schema";
import { RenderBusyError } from "@volumevisual/renderer/headless";
import type { Logger } from "../../logger.ts";
import { imageHash, type QuizImageSize, type QuizImageSpec } from "./image-spec.ts";

/** What the store needs of a renderer: the render pool's `render` (PNG). */
export type RenderPng = (
  params: RenderParams,
  mode: RenderMode,
  size: { width: number; height: number },
) => Promise<Buffer>;

export interface QuizImageRequest {
  quizVersionId: string;
  questionId: string;
  spec: QuizImageSpec;
  size: QuizImageSize;
}

export interface QuizImage {
  png: Buffer;
  /** The content hash, used as the ETag. */
  hash: string;
  /** Whether this call rendered it (false: read from disk or shared with another request). */
  rendered: boolean;
  /** `hit`: the image was on disk already; `miss`: this request waited for its render. */
  cache: "hit" | "miss";
}

export interface PrepareResult {
  /** Images rendered now. */
  rendered: number;
  /** Images that were on disk already (or that a person's request rendered meanwhile). */
  present: number;
  /** Images whose render failed (logged); a person's request tries them again. */
  failed: number;
}

export interface QuizImageStore {
  /** The image's content hash without rendering it (to answer If-None-Match at once). */
  hashOf(request: QuizImageRequest): string;
  get(request: QuizImageRequest): Promise<QuizImage>;
  /** Renders the images missing on disk, one at a time, behind every person's request. */
  prepare(requests: QuizImageRequest[]): Promise<PrepareResult>;
  /** The file an image is kept in. */
  pathOf(request: QuizImageRequest): string;
  /** Drops the images still waiting to be prepared (the server is stopping). */
  close(): void;
}

export interface QuizImageStoreOptions {
  dir: string;
  render: RenderPng;
  log?: Logger;
  /** How long to keep asking a busy render pool before giving up; default 120 s. */
  busyTimeoutMs?: number;
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

interface Task {
  request: QuizImageRequest;
  path: string;
  /** Someone waits for it now (false: only a preparation). */
  urgent: boolean;
  promise: Promise<{ png: Buffer; rendered: boolean }>;
  settle: { resolve: (v: { png: Buffer; rendered: boolean }) => void; reject: (err: unknown) => void };
}

export class QuizImageStoreClosedError extends Error {
  override name = "QuizImageStoreClosedError";
}

export function createQuizImageStore(options: QuizImageStoreOptions): QuizImageStore {
  const busyTimeoutMs = options.busyTimeoutMs ?? 120_000;
  /** Every image waiting or rendering, by file. */
  const tasks = new Map<string, Task>();
  const urgent: Task[] = [];
  const later: Task[] = [];
  let running = false;
  let closed = false;

  const pathOf = (r: QuizImageRequest) => {
    const hash = imageHash(r.spec, r.size);
    return join(options.dir, hash.slice(0, 2), `${hash}.png`);
  };

  async function readIfThere(path: string): Promise<Buffer | null> {
    try {
      return await readFile(path);
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code !== "ENOENT") throw err;
      return null;
    }
  }

  async function renderPatiently(r: QuizImageRequest): Promise<Buffer> {
    const started = Date.now();
    for (let wait = 500; ; wait = Math.min(wait * 2, 5000)) {
      try {
        return await options.render(r.spec.params, r.spec.mode, { width: r.size, height: r.size });
      } catch (err) {
        if (!(err instanceof RenderBusyError) || Date.now() - started > busyTimeoutMs) throw err;
        await sleep(wait);
      }
    }
  }

  async function run(task: Task): Promise<{ png: Buffer; rendered: boolean }> {
    const r = task.request;
    // Another process sharing DATA_DIR, or an earlier start, may have made it since it was queued.
    const there = await readIfThere(task.path);
    if (there) return { png: there, rendered: false };
    const started = Date.now();
    const png = await renderPatiently(r);
    const tmp = `${task.path}.${randomUUID()}.tmp`;
    await mkdir(join(task.path, ".."), { recursive: true });
    try {
      await writeFile(tmp, png);
      await rename(tmp, task.path);
    } catch (err) {
      await rm(tmp, { force: true });
      throw err;
    }
    options.log?.info(
      {
        quizVersion: r.quizVersionId,
        question: r.questionId,
        image: r.spec.name,
        size: r.size,
        ms: Date.now() - started,
        ahead: !task.urgent,
      },
      "quiz image rendered",
    );
    return { png, rendered: true };
  }

  function pump() {
    if (running) return;
    const task = urgent.shift() ?? later.shift();
    if (!task) return;
    running = true;
    run(task)
      .then(task.settle.resolve, task.settle.reject)
      .finally(() => {
        tasks.delete(task.path);
        running = false;
        pump();
      });
  }

  function enqueue(request: QuizImageRequest, path: string, isUrgent: boolean): Task {
    const existing = tasks.get(path);
    if (existing) {
      // A person asks for an image still waiting to be prepared: it goes to the front.
      const at = later.indexOf(existing);
      if (isUrgent && at >= 0) {
        later.splice(at, 1);
        urgent.push(existing);
        existing.urgent = true;
      }
      return existing;
    }
    let settle!: Task["settle"];
    const promise = new Promise<{ png: Buffer; rendered: boolean }>((resolve, reject) => {
      settle = { resolve, reject };
    });
    const task: Task = { request, path, urgent: isUrgent, promise, settle };
    tasks.set(path, task);
    (isUrgent ? urgent : later).push(task);
    pump();
    return task;
  }

  return {
    hashOf: (r) => imageHash(r.spec, r.size),
    pathOf,
    async get(r) {
      const hash = imageHash(r.spec, r.size);
      const path = pathOf(r);
      const there = await readIfThere(path);
      if (there) return { png: there, hash, rendered: false, cache: "hit" };
      const shared = tasks.has(path);
      const done = await enqueue(r, path, true).promise;
      return { png: done.png, hash, rendered: done.rendered && !shared, cache: "miss" };
    },
    async prepare(requests) {
      const result: PrepareResult = { rendered: 0, present: 0, failed: 0 };
      const seen = new Set<string>();
      const waits: Promise<void>[] = [];
      for (const r of requests) {
        const path = pathOf(r);
        if (seen.has(path)) continue;
        seen.add(path);
        if (closed) break;
        try {
          await access(path);
          result.present++;
          continue;
        } catch {
          // Not there yet: render it.
        }
        waits.push(
          enqueue(r, path, false).promise.then(
            (done) => void (done.rendered ? result.rendered++ : result.present++),
            (err: unknown) => {
              if (err instanceof QuizImageStoreClosedError) return;
              result.failed++;
              options.log?.warn(
                { err, quizVersion: r.quizVersionId, question: r.questionId, image: r.spec.name, size: r.size },
                "a quiz image could not be rendered ahead; the first request for it tries again",
              );
            },
          ),
        );
      }
      await Promise.all(waits);
      return result;
    },
    close() {
      closed = true;
      for (const task of later.splice(0)) {
        tasks.delete(task.path);
        task.settle.reject(new QuizImageStoreClosedError("The server is stopping."));
      }
    },
  };
}
