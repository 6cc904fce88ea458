// The embedded database for `npm start` without DATABASE_URL: PGlite (Postgres compiled to WebAssembly) kept in a
// data folder and served over the Postgres wire protocol, so Prisma, the migration CLI, the grading workers and the
// API all talk to it exactly as they would to a real server. It listens on a Unix socket inside the data folder,
// not on a port: the wire server lets every client in without a password (pglite-wire.ts), and a socket in a 0700
// folder (db/data-dir.ts) is reachable by this OS user alone, who can read the database files anyway. A loopback
// port, even with a password, would be open to every user and process of the machine.
import fs, { closeSync, mkdtempSync, openSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { syncBuiltinESMExports } from "node:module";
import { tmpdir } from "node:os";
import { join, resolve, sep } from "node:path";
import { PGlite } from "@electric-sql/pglite";
import { ConfigError } from "../config.ts";
import { secureDataDir } from "./data-dir.ts";
import { serveOverWire } from "./pglite-wire.ts";

/** node-postgres and Prisma reach a Unix socket as `${host}/.s.PGSQL.${port}`, with the default port 5432. */
const SOCKET_NAME = ".s.PGSQL.5432";
/** sun_path holds 108 bytes on Linux (104 on macOS), the final NUL included. */
const MAX_SOCKET_PATH = 100;

export interface EmbeddedDatabase {
  url: string;
  stop(): Promise<void>;
}

export async function startEmbeddedPostgres(dataDir: string): Promise<EmbeddedDatabase> {
  secureDataDir(dataDir);
  const releaseLock = lockDataDir(dataDir);
  const forget = keepFilesPrivate(dataDir);
  const db = await PGlite.create(join(dataDir, "pglite"));
  // A data folder deep enough that the socket's path would not fit gets a private folder (mkdtemp makes it 0700).
  const socketDir =
    Buffer.byteLength(join(dataDir, SOCKET_NAME)) <= MAX_SOCKET_PATH ? dataDir : mkdtempSync(join(tmpdir(), "vv-pg-"));
  const socketPath = join(socketDir, SOCKET_NAME);
  // The lock is ours, so a socket file left here is a crashed process's.
  rmSync(socketPath, { force: true });
  // PGlite runs one query at a time; the wire server multiplexes several client connections onto it.
  const server = await serveOverWire(db, 32, socketPath);
  return {
    url: `postgresql://postgres@localhost/postgres?host=${encodeURIComponent(socketDir)}&sslmode=disable`,
    async stop() {
      await server.stop();
      await db.close();
      rmSync(socketDir === dataDir ? socketPath : socketDir, { recursive: true, force: true });
      forget();
      releaseLock();
    },
  };
}

/**
 * PGlite's Emscripten file system creates every file of the database and then chmods it to 0666, whatever the
 * umask (main.ts). While a data folder is open, chmod under it keeps group and others out: the one place that
 * mode is set, so what PGlite writes later (new tables, WAL segments) is 0600 too.
 */
const privateDirs = new Map<string, number>();
function keepFilesPrivate(dataDir: string): () => void {
  const prefix = resolve(dataDir) + sep;
  privateDirs.set(prefix, (privateDirs.get(prefix) ?? 0) + 1);
  if (!chmodGuarded) {
    chmodGuarded = true;
    const chmodSync = fs.chmodSync;
    fs.chmodSync = (path, mode) => {
      const inside = typeof path === "string" && [...privateDirs.keys()].some((d) => resolve(path).startsWith(d));
      chmodSync(path, inside && typeof mode === "number" ? mode & ~0o077 : mode);
    };
    syncBuiltinESMExports();
  }
  return () => {
    const n = (privateDirs.get(prefix) ?? 1) - 1;
    if (n > 0) privateDirs.set(prefix, n);
    else privateDirs.delete(prefix);
  };
}
let chmodGuarded = false;

/** Two processes on one PGlite folder would corrupt it, so the first one holds a pid lock. */
function lockDataDir(dataDir: string): () => void {
  const lockPath = join(dataDir, "pglite.lock");
  for (let attempt = 0; attempt < 2; attempt++) {
    try {
      const fd = openSync(lockPath, "wx");
      writeFileSync(fd, String(process.pid));
      closeSync(fd);
      return () => rmSync(lockPath, { force: true });
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code !== "EEXIST") throw err;
      const holder = Number(readFileSync(lockPath, "utf8"));
      if (holder && isAlive(holder)) {
        throw new ConfigError(
          `DATA_DIR ${dataDir} is in use by another VolumeVisual process (pid ${holder}); stop it or set DATA_DIR to another folder.`,
        );
      }
      rmSync(lockPath, { force: true }); // a stale lock from a crashed process
    }
  }
  throw new ConfigError(`Could not lock DATA_DIR ${dataDir}; check that it is writable.`);
}

function isAlive(pid: number): boolean {
  try {
    process.kill(pid, 0);
    return true;
  } catch (err) {
    return (err as NodeJS.ErrnoException).code === "EPERM";
  }
}
