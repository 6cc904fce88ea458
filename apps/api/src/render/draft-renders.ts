// Images of a draft's RenderParams for the authoring editor (routes/authoring-render.ts): rendered one at a time,
// kept in a bounded in-memory cache by content hash (the same hash the quiz images use, image-spec.ts, so an image
// is the one students will see), and shared by concurrent requests for the same image. Drafts change with every
// edit, so nothing goes to disk: the cache forgets the least recently used image beyond its entry and byte limits.
import type { RenderMode, RenderParams } from "@volumevisual/quiz-schema";
import { imageHash, type QuizImageSize } from "../quiz/images/image-spec.ts";

export type RenderPng = (params: RenderParams, mode: RenderMode, size: number) => Promise<Buffer>;

export interface DraftImageRequest {
  params: RenderParams;
  mode: RenderMode;
  size: QuizImageSize;
}

export interface DraftImage {
  png: Buffer;
  hash: string;
  /** Whether this call rendered it (false: from the cache, or shared with a request already rendering it). */
  rendered: boolean;
}

export interface DraftRenderOptions {
  render: RenderPng;
  /** Images kept; default 48. */
  maxEntries?: number;
  /** Bytes of PNG kept in all; default 24 MiB. */
  maxBytes?: number;
  /** Renders allowed to wait for their turn; more are refused at once with DraftRendersBusyError. Default 6. */
  maxWaiting?: number;
}

export class DraftRendersBusyError extends Error {
  override name = "DraftRendersBusyError";
}

export interface DraftRenders {
  hashOf(request: DraftImageRequest): string;
  /** `signal`: the asker went away; a render still waiting for its turn is then dropped. */
  get(request: DraftImageRequest, signal?: AbortSignal): Promise<DraftImage>;
  /** What the cache holds now. */
  readonly cached: { entries: number; bytes: number };
}

const isAbort = (err: unknown) => err instanceof Error && err.name === "AbortError";

export function createDraftRenders(options: DraftRenderOptions): DraftRenders {
  const maxEntries = options.maxEntries ?? 48;
  const maxBytes = options.maxBytes ?? 24 * 1024 * 1024;
  const maxWaiting = options.maxWaiting ?? 6;
  // A Map keeps insertion order: the first key is the least recently used.
  const cache = new Map<string, Buffer>();
  let bytes = 0;
  const inFlight = new Map<string, Promise<Buffer>>();
  let queue: Promise<unknown> = Promise.resolve();
  let waiting = 0;

  const hashOf = (r: DraftImageRequest) => imageHash({ name: "reference", mode: r.mode, params: r.params }, r.size);

  function remember(hash: string, png: Buffer) {
    if (png.length > maxBytes) return;
    cache.set(hash, png);
    bytes += png.length;
    while (cache.size > maxEntries || bytes > maxBytes) {
      const [oldest, old] = cache.entries().next().value!;
      cache.delete(oldest);
      bytes -= old.length;
    }
  }

  function renderInTurn(r: DraftImageRequest, hash: string, signal?: AbortSignal): Promise<Buffer> {
    if (waiting >= maxWaiting)
      throw new DraftRendersBusyError(`${waiting} images are already waiting to render; try again in a moment.`);
    waiting++;
    // One at a time: the pool has one page, and its own short queue stays free for a burst elsewhere.
    const run = queue.then(async () => {
      waiting--;
      signal?.throwIfAborted();
      const png = await options.render(r.params, r.mode, r.size);
      remember(hash, png);
      return png;
    });
    queue = run.catch(() => undefined);
    return run;
  }

  return {
    hashOf,
    get cached() {
      return { entries: cache.size, bytes };
    },
    async get(r, signal) {
      const hash = hashOf(r);
      const hit = cache.get(hash);
      if (hit) {
        cache.delete(hash);
        cache.set(hash, hit);
        return { png: hit, hash, rendered: false };
      }
      const shared = inFlight.get(hash);
      if (shared) {
        try {
          return { png: await shared, hash, rendered: false };
        } catch (err) {
          // The request that started it went away before its turn: this one asks again for itself.
          if (!isAbort(err) || signal?.aborted) throw err;
          return this.get(r, signal);
        }
      }
      const work = renderInTurn(r, hash, signal);
      inFlight.set(hash, work);
      try {
        return { png: await work, hash, rendered: true };
      } finally {
        inFlight.delete(hash);
      }
    },
  };
}
