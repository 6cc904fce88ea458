// Builds one volume made in code (synthetic-volumes.ts asks) and hands its samples back without a copy.
import { parentPort, workerData } from "node:worker_threads";
import { syntheticVolume, type SyntheticKind } from "../synthetic/volumes.ts";

const port = parentPort;
if (!port) throw new Error("synthetic-worker.ts runs as a worker thread");
const spec = workerData as { kind: SyntheticKind; size: number };
const volume = syntheticVolume(spec.kind, { size: spec.size });
port.postMessage(volume, [volume.data.buffer as ArrayBuffer]);
