// The browser path without a browser: the panel store and the pipeline client driven through a stand-in worker
// that answers as local-worker.ts does (openLocalFiles on the files it got), and the routing deps.
import type { DatasetDeps } from "../data/dataset-deps.ts";
import { brokenVolumeFiles } from "@volumevisual/volume/testing";
import { isVolumeError } from "@volumevisual/volume";
import { describe, expect, it, vi } from "vitest";
import type { LocalVolumes } from "./local-deps.ts";
import { routingDatasetDeps } from "./local-deps.ts";
import type { LocalRequest, LocalResponse } from "./local-protocol.ts";
import { createLocalPanelStore } from "./local-store.ts";
import { openLocalFiles } from "./open-files.ts";

/** A Worker whose "open" runs openLocalFiles here and answers with the worker's own error message shape. */
function standInWorker(): Worker {
  const worker = {
    onmessage: null as ((e: MessageEvent<LocalResponse>) => void) | null,
    onerror: null,
    terminated: false,
    terminate() {
      this.terminated = true;
    },
    postMessage(request: LocalRequest) {
      if (request.type !== "open") return;
      void (async () => {
        const reply = (data: LocalResponse) =>
          !worker.terminated && worker.onmessage?.({ data } as MessageEvent<LocalResponse>);
        reply({ type: "progress", step: "read", fraction: 0 });
        try {
          const files = await Promise.all(
            request.files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })),
          );
          const opened = await openLocalFiles(files, request.raw);
          if (opened.kind === "needs-raw")
            reply({ type: "needs-raw", name: opened.name, bytes: opened.bytes, guesses: opened.guesses });
          else reply({ type: "error", code: null, message: "unexpectedly opened" });
        } catch (err) {
          reply({ type: "error", code: isVolumeError(err) ? err.code : null, message: (err as Error).message });
        }
      })();
    },
  };
  return worker as unknown as Worker;
}

const noVolumes = {} as LocalVolumes;

describe("broken files through the browser path", () => {
  it("every named broken drop is shown with its file name, its code and a message naming the problem", async () => {
    // The zip budget case needs a 2 KB budget; the page runs with the importers' default (2 GiB).
    const drops = (await brokenVolumeFiles()).filter((d) => d.id !== "zip-over-budget");
    expect(drops.length).toBe(12);
    for (const drop of drops) {
      const onReady = vi.fn();
      const store = createLocalPanelStore({ volumes: noVolumes, onReady, createWorker: standInWorker });
      const files = drop.files.map((f) => new File([f.bytes as Uint8Array<ArrayBuffer>], f.name));
      store.getState().open(files);
      expect(store.getState().job).not.toBeNull();
      await vi.waitFor(() => expect(store.getState().job).toBeNull());
      const { error, label } = store.getState();
      expect(label).toBe(files.length === 1 ? drop.files[0]!.name : `${drop.files[0]!.name} (${files.length} files)`);
      expect({ id: drop.id, code: error?.code, file: error?.file }).toEqual({
        id: drop.id,
        code: drop.code,
        file: label,
      });
      expect(error?.message).toContain(drop.says);
      expect(onReady).not.toHaveBeenCalled();
    }
  });

  it("a headerless file asks for its layout, prefilled with guesses, and Cancel stops a job at once", async () => {
    const store = createLocalPanelStore({ volumes: noVolumes, onReady: () => undefined, createWorker: standInWorker });
    store.getState().open([new File([new Uint8Array(32 * 32 * 32)], "scan.dat")]);
    await vi.waitFor(() => expect(store.getState().question?.kind).toBe("raw"));
    const q = store.getState().question;
    expect(q?.kind === "raw" && q.guesses[0]!.dims).toEqual([32, 32, 32]);
    store.getState().answerRaw({ dims: [32, 32, 32], type: "uint8", endian: "little", spacing: [1, 1, 1] });
    expect(store.getState().job).not.toBeNull();
    store.getState().cancel();
    expect(store.getState().job).toBeNull();
    expect(store.getState().error).toBeNull();
  });
});

describe("routingDatasetDeps", () => {
  it("sends local ids and their URLs to the local volumes, everything else to the server's deps", async () => {
    const disposeRemote = vi.fn();
    const remote = {
      fetchCatalogue: vi.fn(() => Promise.resolve({ version: 1, datasets: [] })),
      fetchDataset: vi.fn(() => Promise.resolve("remote-view")),
      fetchStats: vi.fn(() => Promise.resolve("remote-stats")),
      fetchMesh: vi.fn(() => Promise.resolve("remote-mesh")),
      dispose: disposeRemote,
    } as unknown as DatasetDeps;
    const session = {
      opened: { stats: "local-stats" },
      mesh: vi.fn((i: number) => Promise.resolve(`local-mesh-${i}`)),
    };
    const sessionOf = vi.fn(() => Promise.resolve(session));
    const disposeLocal = vi.fn();
    const local = {
      view: vi.fn(() => Promise.resolve("local-view")),
      session: sessionOf,
      owner: () => undefined,
      dispose: disposeLocal,
    } as unknown as LocalVolumes;
    const deps = routingDatasetDeps(remote, local);
    expect(await deps.fetchDataset("local:0011223344556677")).toBe("local-view");
    expect(await deps.fetchDataset("fuel")).toBe("remote-view");
    const variable = (base: string) => ({ urls: { stats: `${base}/value/stats` } }) as never;
    expect(await deps.fetchStats(variable("local:0011223344556677"), () => undefined)).toBe("local-stats");
    expect(await deps.fetchStats(variable("/api/datasets/fuel"), () => undefined)).toBe("remote-stats");
    const rep = (url: string) => ({ url, bytes: 10 }) as never;
    expect(await deps.fetchMesh(rep("local:0011223344556677/value/meshes/3"), () => undefined)).toBe("local-mesh-3");
    expect(await deps.fetchMesh(rep("/api/datasets/fuel/meshes/3"), () => undefined)).toBe("remote-mesh");
    expect(sessionOf).toHaveBeenCalledWith("local:0011223344556677");
    deps.dispose();
    expect(disposeRemote).toHaveBeenCalledTimes(1);
    expect(disposeLocal).toHaveBeenCalledTimes(1);
  });
});
