// The local pipeline, off the main thread: read the dropped files, parse them (open-files.ts), downsample when
// asked, histogram and gradient statistics, then "opened" (the page shows the volume from here on), then the
// isosurface similarity map and its representatives, a mesh per representative, and the save into "My volumes"
// (local-db.ts), then "ready". From "opened" on it keeps the volume (and later the meshes) and answers the page's
// requests for copies of them (transferred), and marching cubes for other isovalues, between the pipeline's own
// tasks. Cancel before "opened" is the page terminating this worker; after it, a "cancel" message that stops the
// similarity map and meshes and keeps serving the volume. Messages: local-protocol.ts.
import type { DatasetRepresentative, DatasetSimilarity, DatasetStats } from "@volumevisual/quiz-schema";
import {
  computeSimilarityMap,
  createVolume,
  decodeMesh,
  encodeMesh,
  gradientStatistics,
  histogram,
  isVolumeError,
  marchingCubes,
  moments,
  similarityMapPng,
  type IsosurfaceMesh,
  type Volume,
} from "@volumevisual/volume";
import { pickedName } from "../../lib/dom/picked-files.ts";
import { readLocalData, readLocalMeta, saveLocal, type LocalData, type LocalMeta } from "./local-db.ts";
import {
  downsampleByTwo,
  halvingsToFit,
  LOCAL_VOLUME_MAX_BYTES,
  localDatasetView,
  localId,
  volumeBytes,
} from "./local-process.ts";
import type { LocalRequest, LocalResponse, LocalStep, TransferredMesh, TransferredVolume } from "./local-protocol.ts";
import { openLocalFiles, type LocalFile } from "./open-files.ts";
import { browserSimilarityRunner, type DisposableRunner } from "./similarity-runner.ts";

const scope = self as unknown as {
  postMessage(message: LocalResponse, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent<LocalRequest>) => void) | null;
};

let volume: Volume | null = null;
/** Decoded lazily after a load from IndexedDB; straight from marching cubes after processing. */
let meshes: (IsosurfaceMesh | null)[] = [];
let encoded: Uint8Array[] = [];
/** Set by a "cancel" after "opened": the build stops at its next step, the volume stays. */
let cancelled = false;
let runner: DisposableRunner | null = null;

/**
 * How long the build waits, after "opened", for the page to say it has drawn the volume ("shown"): the first frame
 * (the GPU upload, SwiftShader's drawing on a machine without a GPU) is on the page's cores too, and a similarity
 * map started at once on every core slowed it several times over. A page that never draws still gets its build.
 */
const SHOWN_WAIT_MS = 15_000;
let markShown: (() => void) | null = null;
const shown = new Promise<void>((resolve) => (markShown = resolve));

const stopped = () => new DOMException("cancelled", "AbortError");
/** Lets the page's "volume", "extract" and "cancel" messages in between the pipeline's own long steps. */
const yieldToMessages = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

const post = (m: LocalResponse, transfer: Transferable[] = []) => scope.postMessage(m, transfer);
const progress = (step: LocalStep, fraction: number, detail?: string) =>
  post({ type: "progress", step, fraction, ...(detail ? { detail } : {}) });
const round = (v: number, digits: number) => Number(v.toFixed(digits));
const hex = (buffer: ArrayBuffer) => [...new Uint8Array(buffer)].map((b) => b.toString(16).padStart(2, "0")).join("");

async function digest(files: LocalFile[], options: unknown): Promise<string> {
  const parts: string[] = [];
  for (const f of files)
    parts.push(f.name, hex(await crypto.subtle.digest("SHA-256", f.bytes as Uint8Array<ArrayBuffer>)));
  parts.push(JSON.stringify(options ?? null));
  return hex(await crypto.subtle.digest("SHA-256", new TextEncoder().encode(parts.join("\n"))));
}

function copyVolume(v: Volume): [TransferredVolume, Transferable[]] {
  const data = v.data.slice();
  const copy = { dims: v.dims, spacing: v.spacing, origin: v.origin, type: v.type, data };
  return [{ ...copy, range: [v.range[0], v.range[1]] }, [data.buffer]];
}

function copyMesh(mesh: IsosurfaceMesh): [TransferredMesh, Transferable[]] {
  const out = { positions: mesh.positions.slice(), normals: mesh.normals.slice(), indices: mesh.indices.slice() };
  return [out, [out.positions.buffer, out.normals.buffer, out.indices.buffer]];
}

async function open(request: Extract<LocalRequest, { type: "open" }>): Promise<void> {
  progress("read", 0);
  const files: LocalFile[] = [];
  let total = 0;
  for (const [i, file] of request.files.entries()) {
    const name = pickedName(file);
    files.push({ name, bytes: new Uint8Array(await file.arrayBuffer()) });
    total += file.size;
    progress("read", (i + 1) / request.files.length, name);
  }
  const id = localId(await digest(files, { raw: request.raw ?? null, downsample: request.downsample ?? 0 }));

  progress("parse", 0);
  const opened = await openLocalFiles(files, request.raw);
  if (opened.kind === "needs-raw") {
    post({ type: "needs-raw", name: opened.name, bytes: opened.bytes, guesses: opened.guesses });
    return;
  }
  let v = opened.volume;
  const notes = [...opened.notes];
  files.length = 0; // The file bytes can go; only the volume is needed from here on.
  const halvings = halvingsToFit(v.dims, v.type, request.maxBytes ?? LOCAL_VOLUME_MAX_BYTES);
  if (halvings > 0 && !request.downsample) {
    post({
      type: "needs-downsample",
      name: opened.name,
      dims: v.dims,
      voxelType: v.type,
      bytes: volumeBytes(v.dims, v.type),
      halvings,
    });
    return;
  }
  if (request.downsample) {
    const from = v.dims.join("x");
    for (let k = 0; k < request.downsample; k++) {
      progress("parse", k / request.downsample, "downsampling");
      v = downsampleByTwo(v);
    }
    notes.push(`Downsampled from ${from} to ${v.dims.join("x")} (averaging blocks) to fit this browser's memory.`);
  }
  progress("parse", 1);

  progress("stats", 0);
  const hist = histogram(v, 256);
  progress("stats", 0.3);
  const gradient = gradientStatistics(v, 128);
  const stats: DatasetStats = {
    dataset: id,
    variable: "value",
    dims: [...v.dims],
    type: v.type,
    spacing: [...v.spacing],
    range: [v.range[0], v.range[1]],
    ...moments(v),
    histogram: hist,
    gradient,
  };
  progress("stats", 1);

  // Shown from here: the page opens the volume with its default transfer function while the rest is built.
  volume = v;
  const view = (similarity: DatasetSimilarity | null, representatives: DatasetRepresentative[] | null) =>
    localDatasetView({
      id,
      name: opened.name,
      volume: v,
      fileBytes: total,
      stats,
      similarity,
      representatives,
      notes,
      spacingUnit: opened.spacingUnit,
    });
  const [copy, transfer] = copyVolume(v);
  post({ type: "opened", opened: { id, name: opened.name, view: view(null, null), stats }, volume: copy }, transfer);
  await Promise.race([shown, new Promise((resolve) => setTimeout(resolve, SHOWN_WAIT_MS))]);

  try {
    const meta = await build(id, opened.name, v, stats, view);
    post({ type: "ready", meta });
  } catch (err) {
    const isCancel = err instanceof DOMException && err.name === "AbortError";
    const message = err instanceof Error ? err.message : String(err);
    post({ type: "error", code: null, message, build: { cancelled: isCancel } });
  }
}

/** The similarity map, representatives, their meshes and the save: everything after "opened". */
async function build(
  id: string,
  name: string,
  v: Volume,
  stats: DatasetStats,
  view: (similarity: DatasetSimilarity, representatives: DatasetRepresentative[]) => LocalMeta["view"],
): Promise<LocalMeta> {
  const check = () => {
    if (cancelled) throw stopped();
  };
  check();
  progress("similarity", 0);
  runner = browserSimilarityRunner();
  let map;
  try {
    map = await computeSimilarityMap(v, {
      runner,
      onProgress: (stage, done, count) =>
        progress(
          "similarity",
          stage === "fields" ? (0.2 * done) / count : 0.2 + (0.8 * done) / count,
          stage === "fields" ? "distance fields" : "joint histograms",
        ),
    });
  } finally {
    runner.dispose();
    runner = null;
  }
  check();
  const similarity: DatasetSimilarity = {
    dataset: id,
    variable: "value",
    isovalues: map.isovalues.map((x) => round(x, 7)),
    matrix: map.matrix.map((row) => row.map((x) => round(x, 4))),
    representatives: map.representatives.map((x) => round(x, 7)),
    representativeIndices: map.representativeIndices,
    selectionOrder: map.selectionOrder,
    selectionPriority: map.selectionPriority.map((p) => round(p, 5)),
    grid: { dims: map.grid.dims, blockSize: map.grid.blockSize },
  };
  const png = await similarityMapPng(map);
  progress("similarity", 1);

  const representatives: DatasetRepresentative[] = [];
  const built: IsosurfaceMesh[] = [];
  const bytesOf: Uint8Array[] = [];
  for (const [k, index] of map.representativeIndices.entries()) {
    const isovalue = map.isovalues[index] as number;
    progress("meshes", k / map.representativeIndices.length, `isovalue ${round(isovalue, 4)}`);
    await yieldToMessages();
    check();
    const mesh = marchingCubes(v, isovalue);
    const bytes = encodeMesh(mesh, isovalue);
    built.push(mesh);
    bytesOf.push(bytes);
    representatives.push({
      isovalue: similarity.isovalues[index] as number,
      rank: map.selectionOrder.indexOf(index) + 1,
      vertices: mesh.positions.length / 3,
      triangles: mesh.indices.length / 3,
      bytes: bytes.length,
      url: `${id}/value/meshes/${k}`,
    });
  }
  progress("meshes", 1);
  await yieldToMessages();
  check();
  meshes = built;
  encoded = bytesOf;

  progress("save", 0);
  const onDisk = v.data.byteLength + encoded.reduce((a, b) => a + b.length, 0) + png.length;
  const meta: LocalMeta = {
    id,
    name,
    dims: [...v.dims],
    type: v.type,
    bytesOnDisk: onDisk,
    savedAt: new Date().toISOString(),
    view: view(similarity, representatives),
    stats,
    similarity,
    similarityPng: png,
  };
  const data: LocalData = {
    id,
    dims: [...v.dims],
    spacing: [...v.spacing],
    origin: [...v.origin],
    type: v.type,
    range: [v.range[0], v.range[1]],
    data: v.data,
    meshes: encoded,
  };
  // Written only now, whole: a reload never finds a half-built volume in My volumes.
  try {
    await saveLocal(meta, data);
  } catch (err) {
    meta.view.notes = [
      ...meta.view.notes,
      `Not kept in My volumes (${err instanceof Error ? err.message : String(err)}): it is gone when this page closes.`,
    ];
  }
  progress("save", 1);
  return meta;
}

async function load(id: string): Promise<void> {
  const [meta, data] = await Promise.all([readLocalMeta(id), readLocalData(id)]);
  if (!meta || !data) {
    post({ type: "error", code: null, notFound: true, message: `${id} is not in My volumes on this browser` });
    return;
  }
  volume = createVolume({
    dims: data.dims,
    spacing: data.spacing,
    origin: data.origin,
    type: data.type,
    data: data.data,
  });
  encoded = data.meshes;
  meshes = data.meshes.map(() => null);
  post({ type: "ready", meta });
}

scope.onmessage = (event) => {
  const request = event.data;
  void (async () => {
    try {
      if (request.type === "cancel") {
        cancelled = true;
        runner?.dispose();
        markShown?.();
      } else if (request.type === "shown") markShown?.();
      else if (request.type === "open") await open(request);
      else if (request.type === "load") await load(request.id);
      else if (request.type === "volume") {
        if (!volume) throw new Error("no volume is open in this worker");
        const [copy, transfer] = copyVolume(volume);
        post({ type: "volume", volume: copy }, transfer);
      } else if (request.type === "mesh" || request.type === "extract") {
        try {
          let mesh: IsosurfaceMesh;
          if (request.type === "mesh") {
            const bytes = encoded[request.index];
            if (!bytes) throw new Error(`there is no representative mesh ${request.index}`);
            mesh = meshes[request.index] ?? decodeMesh(bytes);
            meshes[request.index] = mesh;
          } else {
            if (!volume) throw new Error("no volume is open in this worker");
            mesh = marchingCubes(volume, request.isovalue);
          }
          const [copy, transfer] =
            request.type === "mesh"
              ? copyMesh(mesh)
              : [mesh, [mesh.positions.buffer, mesh.normals.buffer, mesh.indices.buffer]];
          post({ type: "mesh", id: request.id, mesh: copy }, transfer);
        } catch (err) {
          post({ type: "mesh-error", id: request.id, message: err instanceof Error ? err.message : String(err) });
        }
      }
    } catch (err) {
      post({
        type: "error",
        code: isVolumeError(err) ? err.code : null,
        message: err instanceof Error ? err.message : String(err),
      });
    }
  })();
};
