// Volumes made in code for headless renders ("synthetic:marschner-lobb?size=256" is 16.7 million samples of
// trigonometry, seconds of CPU), built on a worker thread so that the process serving requests (the API) keeps
// answering them meanwhile, and the last few kept, so that renders of one id build it once.
import { Worker } from "node:worker_threads";
import type { Volume } from "@volumevisual/volume";
import { parseSyntheticId, type SyntheticKind } from "../synthetic/volumes.ts";

const KEEP = 4;
const cache = new Map<string, Promise<Volume>>();

function build(spec: { kind: SyntheticKind; size: number }): Promise<Volume> {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL("./synthetic-worker.mjs", import.meta.url), { workerData: spec });
    worker.once("message", (volume: Volume) => resolve(volume));
    worker.once("error", reject);
    worker.once("exit", (code) => {
      if (code !== 0) reject(new Error(`the worker building synthetic:${spec.kind} exited with code ${code}`));
    });
  });
}

/** The volume of a "synthetic:" id, built off the main thread (or remembered); null for other ids. */
export function syntheticVolumeOffThread(id: string): Promise<Volume> | null {
  const spec = parseSyntheticId(id);
  if (!spec) return null;
  const key = `${spec.kind}?size=${spec.size}`;
  let volume = cache.get(key);
  if (volume) cache.delete(key);
  else {
    volume = build(spec);
    volume.catch(() => cache.delete(key));
  }
  cache.set(key, volume);
  while (cache.size > KEEP) cache.delete(cache.keys().next().value!);
  return volume;
}
