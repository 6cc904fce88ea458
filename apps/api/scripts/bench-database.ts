// The database a bench or load script runs on: DATABASE_URL when set (kept), else a throwaway database on the
// machine's Postgres (dropped by `drop`), migrated either way.
import { createThrowawayDatabase, ensureLocalPostgres } from "../../../scripts/lib/postgres.mjs";
import { prismaEnv, repoRoot } from "../../../scripts/lib/prisma-env.mjs";
import { capture } from "../../../scripts/lib/run.mjs";

export interface BenchDatabase {
  url: string;
  /** True when it is a throwaway database made for this run. */
  throwaway: boolean;
  drop(): Promise<void>;
}

export async function benchDatabase(prefix: string): Promise<BenchDatabase> {
  const given = process.env["DATABASE_URL"];
  const made = given ? null : await createThrowawayDatabase(await ensureLocalPostgres(), prefix);
  const url = given ?? made!.url;
  const migrated = await capture(process.execPath, ["scripts/prisma.mjs", "migrate", "deploy"], {
    cwd: repoRoot,
    env: prismaEnv({ DATABASE_URL: url }),
  });
  if (migrated.code !== 0) throw new Error(`migrate deploy failed:\n${migrated.stdout}${migrated.stderr}`);
  return { url, throwaway: made !== null, drop: async () => await made?.drop() };
}
