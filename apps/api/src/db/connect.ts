// Checks at start that the database answers, so a wrong DATABASE_URL fails in seconds with a clear line
// rather than as a hung request later.
import pg from "pg";
import { ConfigError } from "../config.ts";

export async function assertReachable(url: string, timeoutMs: number): Promise<void> {
  const client = new pg.Client({ connectionString: url, connectionTimeoutMillis: timeoutMs });
  client.on("error", () => undefined); // a dropped connection fails the query below; it must not end the process
  try {
    await client.connect();
    await client.query("SELECT 1");
  } catch (err) {
    const { hostname, port, pathname } = new URL(url);
    const reason = describe(err);
    throw new ConfigError(
      `DATABASE_URL: cannot use Postgres at ${hostname || "localhost"}:${port || 5432}${pathname} (${reason}); start the server or fix DATABASE_URL.`,
    );
  } finally {
    await client.end().catch(() => undefined);
  }
}

function describe(err: unknown): string {
  const e = err as { code?: string; message?: string };
  if (e.code === "ECONNREFUSED") return "connection refused";
  if (e.code === "ENOTFOUND") return "unknown host";
  if (e.code === "28P01") return "wrong password";
  if (e.code === "3D000") return "no such database";
  if (e.code === "28000") return "role not allowed";
  if (/timeout/i.test(e.message ?? "")) return "timed out";
  return (e.message ?? String(err)).split("\n")[0] ?? "unknown error";
}
