// Fetching what the study component needs, with progress people can see: bodies are read as
// streams and reported as they arrive, and outputs that the server is still building (503 with the build's
// progress, apps/api routes/datasets.ts) are waited for and retried, reporting that progress too.
import { errorOf } from "../../lib/http/http-error.ts";
import { DatasetBuildingErrorSchema } from "@volumevisual/quiz-schema";

export interface ByteProgress {
  received: number;
  /** Bytes expected, when the server said (Content-Length of an uncompressed transfer); null when unknown. */
  total: number | null;
}

/**
 * The body's bytes, reporting progress. With Content-Encoding the browser inflates as it reads, so Content-Length
 * (compressed) says nothing about the bytes seen: `expected` (a size the caller knows) is used instead, if any.
 */
export async function fetchBytes(
  url: string,
  options: { signal?: AbortSignal; onProgress?: (p: ByteProgress) => void; expected?: number } = {},
): Promise<Uint8Array> {
  const res = await fetch(url, { credentials: "same-origin", ...(options.signal ? { signal: options.signal } : {}) });
  if (!res.ok) throw await errorOf(res);
  const encoded = (res.headers.get("content-encoding") ?? "identity") !== "identity";
  const length = Number(res.headers.get("content-length"));
  const total = !encoded && length > 0 ? length : (options.expected ?? null);
  if (!res.body) return new Uint8Array(await res.arrayBuffer());
  const reader = res.body.getReader();
  const chunks: Uint8Array[] = [];
  let received = 0;
  options.onProgress?.({ received, total });
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    received += value.byteLength;
    options.onProgress?.({ received, total: total === null ? null : Math.max(total, received) });
  }
  if (chunks.length === 1) return chunks[0]!;
  const out = new Uint8Array(received);
  let offset = 0;
  for (const c of chunks) {
    out.set(c, offset);
    offset += c.byteLength;
  }
  return out;
}

export async function fetchJson(url: string, signal?: AbortSignal): Promise<unknown> {
  const res = await fetch(url, { credentials: "same-origin", ...(signal ? { signal } : {}) });
  if (!res.ok) throw await errorOf(res);
  return res.json();
}

export interface BuildWait {
  state: string;
  stage: string | null;
  fraction: number;
  message: string;
}

const sleep = (ms: number, signal?: AbortSignal) =>
  new Promise<void>((resolve, reject) => {
    const timer = setTimeout(resolve, ms);
    signal?.addEventListener(
      "abort",
      () => {
        clearTimeout(timer);
        reject(signal.reason instanceof Error ? signal.reason : new DOMException("aborted", "AbortError"));
      },
      { once: true },
    );
  });

/**
 * A derived output (stats, similarity map, mesh): while the server answers 503 "building", report its progress and
 * ask again after Retry-After. Other failures throw.
 */
export async function fetchBuilt<T>(
  url: string,
  read: (res: Response) => Promise<T>,
  options: { signal?: AbortSignal; onWait?: (wait: BuildWait) => void; maxWaits?: number } = {},
): Promise<T> {
  for (let attempt = 0; ; attempt++) {
    const res = await fetch(url, { credentials: "same-origin", ...(options.signal ? { signal: options.signal } : {}) });
    if (res.ok) return read(res);
    if (res.status !== 503 || attempt >= (options.maxWaits ?? 120)) throw await errorOf(res);
    let wait: BuildWait = { state: "building", stage: null, fraction: 0, message: "Being prepared on the server." };
    try {
      const body = DatasetBuildingErrorSchema.parse(await res.json());
      wait = {
        state: body.build?.state ?? "building",
        stage: body.build?.stage ?? null,
        fraction: body.build?.fraction ?? 0,
        message: body.error.message,
      };
    } catch {
      // A 503 from something in between (a proxy): no progress to show, just wait.
    }
    options.onWait?.(wait);
    const after = Number(res.headers.get("retry-after"));
    await sleep(Math.min(10, after > 0 ? after : 2) * 1000, options.signal);
  }
}
