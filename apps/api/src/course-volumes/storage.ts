// Where shared course volumes are kept, behind an interface small enough for an object store to implement later:
// put, get, delete and list by key ("catalogue/<id>.json", "volumes/<id>/value.nrrd"). The filesystem
// implementation keeps each key as a file under one folder in DATA_DIR, written to a temporary name and renamed
// into place, so a crash never leaves half a file. The build pipeline and the headless renderer read volumes by
// path (datasets/src/build/pipeline.ts, the renderer's headless catalogue), so a store also says where its
// objects are on this machine (`localRoot`): an object store would keep a local copy there.
import { createReadStream, createWriteStream } from "node:fs";
import { mkdir, readdir, rename, rm, stat } from "node:fs/promises";
import { dirname, join, relative, sep } from "node:path";
import { Readable } from "node:stream";
import { pipeline } from "node:stream/promises";
import { randomUUID } from "node:crypto";

export interface StoredObject {
  key: string;
  bytes: number;
}

export interface VolumeStorage {
  put(key: string, body: Uint8Array | Readable): Promise<void>;
  /** The object's bytes as a stream, or null when there is no such key. */
  get(key: string): Promise<Readable | null>;
  /** Removes the key; nothing happens when it is already gone. */
  delete(key: string): Promise<void>;
  /** Every key that starts with `prefix`, in key order. */
  list(prefix: string): Promise<StoredObject[]>;
  /** The folder where key K is the file `<localRoot>/K` (the catalogue root the pipeline and renderer read). */
  readonly localRoot: string;
}

/** Keys are made by this module's callers from ids they checked, never from a client's text; still, no escapes. */
const SAFE_KEY = /^[a-z0-9][a-z0-9._-]*(\/[a-z0-9][a-z0-9._-]*)*$/;

export function fileVolumeStorage(root: string): VolumeStorage {
  const pathOf = (key: string) => {
    if (!SAFE_KEY.test(key) || key.split("/").some((part) => part === ".."))
      throw new Error(`not a storage key: ${key}`);
    return join(root, ...key.split("/"));
  };
  return {
    localRoot: root,
    async put(key, body) {
      const path = pathOf(key);
      await mkdir(dirname(path), { recursive: true });
      const temporary = `${path}.${randomUUID()}.tmp`;
      try {
        await pipeline(body instanceof Readable ? body : Readable.from([body]), createWriteStream(temporary));
        await rename(temporary, path);
      } catch (err) {
        await rm(temporary, { force: true });
        throw err;
      }
    },
    async get(key) {
      const path = pathOf(key);
      const info = await stat(path).catch(() => null);
      return info?.isFile() ? createReadStream(path) : null;
    },
    async delete(key) {
      await rm(pathOf(key), { force: true });
    },
    async list(prefix) {
      const found: StoredObject[] = [];
      const walk = async (dir: string) => {
        const entries = await readdir(dir, { withFileTypes: true }).catch(() => []);
        for (const e of entries) {
          const path = join(dir, e.name);
          if (e.isDirectory()) await walk(path);
          else if (e.isFile() && !e.name.endsWith(".tmp")) {
            const key = relative(root, path).split(sep).join("/");
            if (key.startsWith(prefix)) found.push({ key, bytes: (await stat(path)).size });
          }
        }
      };
      await walk(root);
      return found.sort((a, b) => (a.key < b.key ? -1 : a.key > b.key ? 1 : 0));
    },
  };
}
