// The page's side of the prebuilt mesh worker (mesh-worker.ts): one worker for the page's life, one request per
// mesh, cancelled with its AbortSignal (the request rejects with an AbortError, as fetch does).
import type { DatasetRepresentative } from "@volumevisual/quiz-schema";
import type { IsoMesh } from "@volumevisual/renderer";
import type { ByteProgress } from "./http.ts";
import type { MeshLevel } from "./mesh-levels.ts";
import type { MeshTiming, MeshWorkerReply, MeshWorkerRequest } from "./mesh-worker-protocol.ts";

interface Pending {
  url: string;
  resolve: (mesh: IsoMesh) => void;
  reject: (err: Error) => void;
  onProgress: (p: ByteProgress) => void;
}

export interface MeshClient {
  fetchMesh(
    rep: DatasetRepresentative,
    onProgress: (p: ByteProgress) => void,
    signal?: AbortSignal,
    level?: MeshLevel,
  ): Promise<IsoMesh>;
  dispose(): void;
}

/**
 * Where a mesh's time went, for the browser's profiler and the study bench: "vv:study:mesh-bytes" from the request
 * to its last byte, "vv:study:mesh-decode" for the worker's decoding (detail: the URL and the triangles).
 */
function markMeshTiming(url: string, t: MeshTiming, triangles: number): void {
  if (typeof performance.measure !== "function") return;
  const at = (epoch: number) => Math.max(0, epoch - performance.timeOrigin);
  const detail = { url, triangles };
  try {
    performance.measure("vv:study:mesh-bytes", { start: at(t.requested), end: at(t.received), detail });
    performance.measure("vv:study:mesh-decode", { start: at(t.received), end: at(t.decoded), detail });
  } catch {
    // A clock that went backwards makes no measure; the mesh itself is fine.
  }
}

const abortError = () => new DOMException("The mesh request was replaced.", "AbortError");

export function createMeshClient(
  createWorker: () => Worker = () =>
    new Worker(new URL("./mesh-worker.ts", import.meta.url), { type: "module", name: "vv-mesh-decoder" }),
): MeshClient {
  let worker: Worker | null = null;
  let next = 0;
  const pending = new Map<number, Pending>();

  const failAll = (message: string) => {
    for (const p of pending.values()) p.reject(new Error(message));
    pending.clear();
  };

  function ensureWorker(): Worker {
    if (worker) return worker;
    const w = createWorker();
    w.onmessage = (e: MessageEvent<MeshWorkerReply>) => {
      const reply = e.data;
      const p = pending.get(reply.id);
      if (!p) return;
      if (reply.kind === "progress") p.onProgress({ received: reply.received, total: reply.total });
      else {
        pending.delete(reply.id);
        if (reply.kind === "mesh") {
          markMeshTiming(p.url, reply.timing, reply.indices.length / 3);
          p.resolve({ positions: reply.positions, normals: reply.normals, indices: reply.indices });
        } else p.reject(new Error(reply.message));
      }
    };
    w.onerror = (e) => {
      e.preventDefault();
      failAll(`The mesh decoder stopped: ${e.message || "the worker failed to start"}.`);
      w.terminate();
      worker = null;
    };
    worker = w;
    return w;
  }

  return {
    fetchMesh(rep, onProgress, signal, level = "full") {
      if (signal?.aborted) return Promise.reject(abortError());
      const id = ++next;
      const w = ensureWorker();
      return new Promise<IsoMesh>((resolve, reject) => {
        const file = level === "coarse" && rep.coarse ? rep.coarse : { url: rep.url, meshBytes: rep.meshBytes };
        pending.set(id, { url: file.url, resolve, reject, onProgress });
        signal?.addEventListener(
          "abort",
          () => {
            if (!pending.delete(id)) return;
            w.postMessage({ id, kind: "cancel" } satisfies MeshWorkerRequest);
            reject(abortError());
          },
          { once: true },
        );
        // The worker resolves URLs against its own script's address: give it an absolute one.
        const url = new URL(file.url, location.href).href;
        w.postMessage({ id, kind: "fetch", url, expected: file.meshBytes ?? null } satisfies MeshWorkerRequest);
      });
    },
    dispose() {
      failAll("The page closed the mesh decoder.");
      worker?.terminate();
      worker = null;
    },
  };
}
