// The prebuilt mesh worker: fetches a VVM2 mesh (apps/api routes/datasets.ts), reporting its bytes as they stream
// in, decodes it with meshoptimizer's WASM decoder (volume mesh/compressed-mesh.ts) off the main thread, and
// hands the arrays back by transfer (no copy). Protocol: mesh-worker-protocol.ts.
import { decodeCompressedMesh } from "@volumevisual/volume";
import type { MeshWorkerReply, MeshWorkerRequest } from "./mesh-worker-protocol.ts";

const scope = self as unknown as {
  postMessage(message: MeshWorkerReply, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent<MeshWorkerRequest>) => void) | null;
};
const running = new Map<number, AbortController>();

// Epoch milliseconds: the worker's clock and the page's have different origins.
const epoch = () => performance.timeOrigin + performance.now();

async function load(id: number, url: string, expected: number | null, signal: AbortSignal): Promise<void> {
  const requested = epoch();
  const res = await fetch(url, { credentials: "same-origin", signal });
  if (!res.ok) {
    let message = `The server answered ${res.status} for the isosurface mesh.`;
    try {
      const body = (await res.json()) as { error?: { message?: string } };
      if (body.error?.message) message = body.error.message;
    } catch {
      // Not the API's JSON error: the status says enough.
    }
    throw new Error(message);
  }
  const encoded = (res.headers.get("content-encoding") ?? "identity") !== "identity";
  const length = Number(res.headers.get("content-length"));
  const total = !encoded && length > 0 ? length : expected;
  const chunks: Uint8Array[] = [];
  let received = 0;
  let reported = 0;
  scope.postMessage({ id, kind: "progress", received, total });
  const reader = res.body!.getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    received += value.byteLength;
    // A message per 256 KiB is plenty for a progress bar.
    if (received - reported >= 262_144) {
      reported = received;
      scope.postMessage({ id, kind: "progress", received, total: total === null ? null : Math.max(total, received) });
    }
  }
  let bytes: Uint8Array;
  if (chunks.length === 1) bytes = chunks[0]!;
  else {
    bytes = new Uint8Array(received);
    let at = 0;
    for (const c of chunks) {
      bytes.set(c, at);
      at += c.byteLength;
    }
  }
  scope.postMessage({ id, kind: "progress", received, total: received });
  const arrived = epoch();
  const mesh = await decodeCompressedMesh(bytes);
  if (signal.aborted) return;
  const timing = { requested, received: arrived, decoded: epoch() };
  const { positions, normals, indices } = mesh;
  scope.postMessage({ id, kind: "mesh", positions, normals, indices, timing }, [
    mesh.positions.buffer,
    mesh.normals.buffer,
    mesh.indices.buffer,
  ]);
}

scope.onmessage = (e) => {
  const request = e.data;
  if (request.kind === "cancel") {
    running.get(request.id)?.abort();
    running.delete(request.id);
    return;
  }
  const controller = new AbortController();
  running.set(request.id, controller);
  load(request.id, request.url, request.expected, controller.signal)
    .catch((err: unknown) => {
      if (controller.signal.aborted) return;
      scope.postMessage({ id: request.id, kind: "error", message: err instanceof Error ? err.message : String(err) });
    })
    .finally(() => running.delete(request.id));
};
