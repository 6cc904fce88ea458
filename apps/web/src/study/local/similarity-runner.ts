// computeSimilarityMap's runner in a browser: a small pool of Web Workers (similarity-task.worker.ts) around
// runSimilarityTask, started from the pipeline worker so none of it touches the page's thread. One worker per core
// (up to 4): the page is open on the volume by then and mostly idle, and the pipeline worker only waits for these.
// Buffers are shared where the page is cross-origin isolated; otherwise a fields task gets a copy of only its own
// slice of the bins and sends it back transferred. Falls back to running inline where workers cannot start workers.
// `dispose` (the end, or Cancel) stops the pool and rejects what is still waiting with an AbortError.
import { inlineRunner, type SimilarityResult, type SimilarityRunner, type SimilarityTask } from "@volumevisual/volume";

export interface DisposableRunner extends SimilarityRunner {
  dispose(): void;
}

/** Pool size: every core, at least one, at most four (the map's tasks are sized by it: similarity-map.ts). */
export function similarityWorkerCount(cores: number | undefined): number {
  return Math.max(1, Math.min(4, cores || 2));
}

export function browserSimilarityRunner(size?: number): DisposableRunner {
  const count = size ?? similarityWorkerCount(typeof navigator !== "undefined" ? navigator.hardwareConcurrency : 2);
  if (typeof Worker === "undefined") return { ...inlineRunner, dispose: () => undefined };
  const shared = typeof crossOriginIsolated !== "undefined" && crossOriginIsolated;
  const workers = Array.from(
    { length: count },
    () => new Worker(new URL("./similarity-task.worker.ts", import.meta.url), { type: "module" }),
  );
  const idle = [...workers];
  const queue: { start: () => void; reject: (e: Error) => void }[] = [];
  const pending = new Map<number, { resolve: (r: SimilarityResult) => void; reject: (e: Error) => void }>();
  let nextId = 0;
  let disposed = false;
  for (const w of workers) {
    w.onmessage = (e: MessageEvent<{ id: number; result?: SimilarityResult; error?: string }>) => {
      const p = pending.get(e.data.id);
      pending.delete(e.data.id);
      idle.push(w);
      queue.shift()?.start();
      if (!p) return;
      if (e.data.result) p.resolve(e.data.result);
      else p.reject(new Error(`similarity map: ${e.data.error ?? "the task failed"}`));
    };
    w.onerror = (e) => {
      for (const p of pending.values()) p.reject(new Error(`similarity map worker failed: ${e.message}`));
      pending.clear();
    };
  }
  const dispatch = (task: SimilarityTask) =>
    new Promise<SimilarityResult>((resolve, reject) => {
      if (disposed) return reject(new DOMException("cancelled", "AbortError"));
      const start = () => {
        const w = idle.pop()!;
        const id = ++nextId;
        pending.set(id, { resolve, reject });
        if (task.kind === "fields" && !shared) {
          const bins = task.bins.slice();
          w.postMessage({ id, task: { ...task, bins } }, [bins.buffer]);
        } else w.postMessage({ id, task });
      };
      if (idle.length > 0) start();
      else queue.push({ start, reject });
    });
  return {
    concurrency: count,
    allocate: (bytes) => (shared ? new Uint8Array(new SharedArrayBuffer(bytes)) : new Uint8Array(bytes)),
    run: dispatch,
    dispose: () => {
      if (disposed) return;
      disposed = true;
      workers.forEach((w) => w.terminate());
      const abort = new DOMException("cancelled", "AbortError");
      for (const p of pending.values()) p.reject(abort);
      pending.clear();
      for (const q of queue.splice(0)) q.reject(abort);
    },
  };
}
