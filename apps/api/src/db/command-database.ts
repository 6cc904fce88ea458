// The database of a command-line tool (`npm run lti`, `npm run demo-class`): DATABASE_URL when set, else the embedded
// database in DATA_DIR (which only one process may open, so the server must be stopped), migrated first.
import { isAbsolute, resolve } from "node:path";
import type { Config } from "../config.ts";
import { closeDb, createDb, type Db } from "./client.ts";
import { startEmbeddedPostgres, type EmbeddedDatabase } from "./embedded.ts";
import { applyMigrations, pendingMigrationsAt, repoRoot } from "./migrations.ts";

/** Opens the database, runs `use` on it, and closes everything it opened, whatever `use` does. */
export async function withCommandDatabase<T>(
  config: Config,
  poolSize: number,
  use: (db: Db) => Promise<T>,
): Promise<T> {
  let embedded: EmbeddedDatabase | null = null;
  let db: Db | null = null;
  try {
    let url = config.DATABASE_URL;
    if (!url) {
      // What it writes into DATA_DIR is this user's alone, as for the server (main.ts).
      process.umask(0o077);
      embedded = await startEmbeddedPostgres(
        isAbsolute(config.DATA_DIR) ? config.DATA_DIR : resolve(repoRoot, config.DATA_DIR),
      );
      url = embedded.url;
    }
    if ((await pendingMigrationsAt(url)).length > 0) await applyMigrations(url);
    db = createDb(url, { poolSize });
    return await use(db);
  } finally {
    if (db) await closeDb(db);
    await embedded?.stop();
  }
}
