// "My volumes": local volumes and everything processed from them, kept in this browser's IndexedDB (never sent
// anywhere). Two stores, so listing never reads voxels: `meta` holds the small part (the data set view, statistics,
// similarity map, its picture) and `data` the voxels and the encoded representative meshes. The pipeline worker
// (local-worker.ts) writes and reads the large records; the page only lists and removes.
import type { DatasetSimilarity, DatasetStats, DatasetView } from "@volumevisual/quiz-schema";
import type { Vec3, VoxelArray, VoxelType } from "@volumevisual/volume";

export const LOCAL_DB_NAME = "volumevisual-local";
const DB_VERSION = 1;

export interface LocalMeta {
  id: string;
  name: string;
  dims: Vec3;
  type: VoxelType;
  /** Bytes this entry takes in IndexedDB: voxels, meshes and the map's picture. */
  bytesOnDisk: number;
  savedAt: string;
  view: DatasetView;
  stats: DatasetStats;
  similarity: DatasetSimilarity;
  /** similarity.png. */
  similarityPng: Uint8Array;
}

export interface LocalData {
  id: string;
  spacing: Vec3;
  origin: Vec3;
  type: VoxelType;
  dims: Vec3;
  range: [number, number];
  data: VoxelArray;
  /** VVM1 (packages/volume mesh-codec) per representative, in the view's order. */
  meshes: Uint8Array[];
}

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error("IndexedDB request failed"));
  });
}

function done(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error("IndexedDB transaction failed"));
    tx.onabort = () => reject(tx.error ?? new Error("IndexedDB transaction was aborted (is the disk full?)"));
  });
}

export function openLocalDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const open = indexedDB.open(LOCAL_DB_NAME, DB_VERSION);
    open.onupgradeneeded = () => {
      const db = open.result;
      if (!db.objectStoreNames.contains("meta")) db.createObjectStore("meta", { keyPath: "id" });
      if (!db.objectStoreNames.contains("data")) db.createObjectStore("data", { keyPath: "id" });
    };
    open.onsuccess = () => resolve(open.result);
    open.onerror = () => reject(open.error ?? new Error("IndexedDB is not available in this browser"));
    open.onblocked = () => reject(new Error("My volumes is open in an older tab: close it and try again"));
  });
}

async function withDb<T>(run: (db: IDBDatabase) => Promise<T>): Promise<T> {
  const db = await openLocalDb();
  try {
    return await run(db);
  } finally {
    db.close();
  }
}

export const saveLocal = (meta: LocalMeta, data: LocalData) =>
  withDb(async (db) => {
    const tx = db.transaction(["meta", "data"], "readwrite");
    tx.objectStore("data").put(data);
    tx.objectStore("meta").put(meta);
    await done(tx);
  });

export const readLocalMeta = (id: string) =>
  withDb(async (db) => (await request(db.transaction("meta").objectStore("meta").get(id))) as LocalMeta | undefined);

export const readLocalData = (id: string) =>
  withDb(async (db) => (await request(db.transaction("data").objectStore("data").get(id))) as LocalData | undefined);

/** The list for "My volumes": newest first, without the large fields. */
export const listLocal = () =>
  withDb(async (db) => {
    const all = (await request(db.transaction("meta").objectStore("meta").getAll())) as LocalMeta[];
    return all
      .map(({ id, name, dims, type, bytesOnDisk, savedAt }) => ({ id, name, dims, type, bytesOnDisk, savedAt }))
      .sort((a, b) => b.savedAt.localeCompare(a.savedAt));
  });
export type LocalListEntry = Awaited<ReturnType<typeof listLocal>>[number];

export const removeLocal = (id: string) =>
  withDb(async (db) => {
    const tx = db.transaction(["meta", "data"], "readwrite");
    tx.objectStore("meta").delete(id);
    tx.objectStore("data").delete(id);
    await done(tx);
  });
