// The embedded database for `npm start` without DATABASE_URL: PGlite (Postgres compiled to WebAssembly) kept in a
// data folder and served over the Postgres wire protocol on a loopback port, so Prisma, the migration CLI and the
// API all talk to it exactly as they would to a real server.
import { closeSync, mkdirSync, openSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { PGlite } from "@electric-sql/pglite";
import { ConfigError } from "../config.ts";
import { serveOverWire } from "./pglite-wire.ts";

export interface EmbeddedDatabase {
  url: string;
  stop(): Promise<void>;
}

export async function startEmbeddedPostgres(dataDir: string): Promise<EmbeddedDatabase> {
  mkdirSync(dataDir, { recursive: true });
  const releaseLock = lockDataDir(dataDir);
  const db = await PGlite.create(join(dataDir, "pglite"));
  // PGlite runs one query at a time; the wire server multiplexes several client connections onto it.
  const server = await serveOverWire(db, 32);
  const port = Number(server.address.split(":").pop());
  return {
    url: `postgresql://postgres:postgres@127.0.0.1:${port}/postgres?sslmode=disable`,
    async stop() {
      await server.stop();
      await db.close();
      releaseLock();
    },
  };
}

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
