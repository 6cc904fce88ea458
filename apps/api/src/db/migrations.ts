// Migrations are the committed SQL under prisma/migrations, applied by Prisma's own `migrate deploy` (run through
// scripts/prisma.mjs, which carries the offline workarounds). Readiness compares that folder with what
// `_prisma_migrations` says is applied.
import { spawn } from "node:child_process";
import { readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import pg from "pg";
import { ConfigError } from "../config.ts";
import type { Db } from "./client.ts";

export const repoRoot = fileURLToPath(new URL("../../../../", import.meta.url));
const migrationsDir = fileURLToPath(new URL("../../../../prisma/migrations/", import.meta.url));
const prismaScript = fileURLToPath(new URL("../../../../scripts/prisma.mjs", import.meta.url));

export function committedMigrations(): string[] {
  return readdirSync(migrationsDir, { withFileTypes: true })
    .filter((d) => d.isDirectory())
    .map((d) => d.name)
    .sort();
}

export function applyMigrations(url: string): Promise<void> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [prismaScript, "migrate", "deploy"], {
      cwd: repoRoot,
      env: { ...process.env, DATABASE_URL: url },
      stdio: ["ignore", "pipe", "pipe"],
    });
    let output = "";
    child.stdout.on("data", (d: Buffer) => (output += d.toString()));
    child.stderr.on("data", (d: Buffer) => (output += d.toString()));
    child.on("error", reject);
    child.on("exit", (code) => {
      if (code === 0) resolve();
      else {
        const line = output.split("\n").find((l) => /error/i.test(l)) ?? output.trim().split("\n").pop() ?? "";
        reject(
          new ConfigError(
            `Database migration failed: ${line.trim()}. Check that DATABASE_URL points at a VolumeVisual database.`,
          ),
        );
      }
    });
  });
}

/**
 * Committed migrations not yet applied, read with a plain connection before Prisma exists. Start-up runs the
 * migration CLI (several seconds of WebAssembly start-up) only when this is non-empty.
 */
export async function pendingMigrationsAt(url: string): Promise<string[]> {
  const client = new pg.Client({ connectionString: url });
  client.on("error", () => undefined); // a dropped connection fails the query below; it must not end the process
  await client.connect();
  try {
    const { rows } = await client.query<{ migration_name: string }>(
      "SELECT migration_name FROM _prisma_migrations WHERE finished_at IS NOT NULL AND rolled_back_at IS NULL",
    );
    const applied = new Set(rows.map((r) => r.migration_name));
    return committedMigrations().filter((m) => !applied.has(m));
  } catch (err) {
    if ((err as { code?: string }).code === "42P01") return committedMigrations(); // no migrations table yet
    throw err;
  } finally {
    await client.end();
  }
}

/** Names of committed migrations that the database has not finished applying. */
export async function pendingMigrations(db: Db): Promise<string[]> {
  const rows = await db.$queryRaw<{ migration_name: string }[]>`
    SELECT migration_name FROM _prisma_migrations WHERE finished_at IS NOT NULL AND rolled_back_at IS NULL`;
  const applied = new Set(rows.map((r) => r.migration_name));
  return committedMigrations().filter((m) => !applied.has(m));
}
