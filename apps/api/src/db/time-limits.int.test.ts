// Every wait on the database is bounded. A transaction elsewhere that holds an attempt's row for 20 s (a stuck
// submit, an operator's session) makes the save answer 503 with Retry-After after the save's lock timeout instead
// of hanging; a statement that runs past statement_timeout is cancelled and answered the same way; and /readyz
// turns 503 within its bound while the database does not answer at all, and 200 again once it does.
import pg from "pg";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { READY_TIMEOUT_MS } from "../routes/health.ts";
import { testCourse } from "../testing/course.ts";
import { startFrozenProxy, type FrozenProxy } from "../testing/frozen-proxy.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import type { Client } from "../testing/clients.ts";

const LOCK_TIMEOUT_MS = 500;
const STATEMENT_TIMEOUT_MS = 1000;

let server: TestServer;
let proxy: FrozenProxy;
let other: pg.Client;
let student: Client;
let attemptId = "";
let placementId = "";

beforeAll(async () => {
  proxy = await startFrozenProxy(inject("databaseUrl"));
  server = await startTestServer({
    DATABASE_URL: proxy.url,
    DB_SAVE_LOCK_TIMEOUT_MS: String(LOCK_TIMEOUT_MS),
    DB_STATEMENT_TIMEOUT_MS: String(STATEMENT_TIMEOUT_MS),
  });
  const course = await testCourse(server, "time-limits");
  placementId = course.placementId;
  student = await course.member("Lena Locked", "student");
  const started = await student.call<{ attempt: { id: string } }>("POST", `/api/placements/${placementId}/attempts`);
  attemptId = started.body.attempt.id;
  other = new pg.Client({ connectionString: inject("databaseUrl") });
  await other.connect();
});

afterAll(async () => {
  proxy?.thaw();
  await other?.end();
  await server?.close();
  await proxy?.close();
});

const timed = async <T>(work: () => Promise<T>): Promise<[T, number]> => {
  const started = Date.now();
  const value = await work();
  return [value, Date.now() - started];
};

describe("database time limits", () => {
  it("answers a save 503 with Retry-After after the lock timeout while another transaction holds the attempt", async () => {
    const body = (version: number) => ({ version, value: { kind: "single-choice", optionId: "a" } });
    expect((await student.call("PUT", `/api/attempts/${attemptId}/answers/q2`, body(1))).status).toBe(200);
    await other.query("BEGIN");
    await other.query(`SELECT 1 FROM "Attempt" WHERE id = $1::uuid FOR UPDATE`, [attemptId]);
    const release = setTimeout(() => void other.query("ROLLBACK"), 20_000);
    try {
      const [res, ms] = await timed(() =>
        server.fetch(`/api/attempts/${attemptId}/answers/q2`, {
          method: "PUT",
          headers: { cookie: student.cookie!, "content-type": "application/json" },
          body: JSON.stringify(body(2)),
          signal: AbortSignal.timeout(10_000),
        }),
      );
      expect(res.status).toBe(503);
      expect(res.headers.get("retry-after")).toBe("2");
      expect(((await res.json()) as { error: { code: string } }).error.code).toBe("database_unavailable");
      expect(ms).toBeGreaterThanOrEqual(LOCK_TIMEOUT_MS - 50);
      expect(ms).toBeLessThan(LOCK_TIMEOUT_MS + 1500);
      console.info(`save behind a held row lock answered 503 in ${ms} ms (lock timeout ${LOCK_TIMEOUT_MS} ms)`);
    } finally {
      clearTimeout(release);
      await other.query("ROLLBACK");
    }
    // Once the lock is gone the same save goes through.
    expect((await student.call("PUT", `/api/attempts/${attemptId}/answers/q2`, body(2))).status).toBe(200);
  });

  it("cancels a statement that runs past statement_timeout and answers 503 with Retry-After", async () => {
    await other.query("BEGIN");
    await other.query(`LOCK TABLE "ResourceLink" IN ACCESS EXCLUSIVE MODE`);
    try {
      const [res, ms] = await timed(() =>
        server.fetch(`/api/placements/${placementId}`, {
          headers: { cookie: student.cookie! },
          signal: AbortSignal.timeout(10_000),
        }),
      );
      expect(res.status).toBe(503);
      expect(res.headers.get("retry-after")).toBe("2");
      expect(ms).toBeLessThan(STATEMENT_TIMEOUT_MS + 1500);
      console.info(`a Prisma query stuck behind a table lock answered 503 in ${ms} ms`);
    } finally {
      await other.query("ROLLBACK");
    }
    expect((await student.call("GET", `/api/placements/${placementId}`)).status).toBe(200);
  });

  it("reports not ready within its bound while the database does not answer, and ready once it does", async () => {
    expect((await server.fetch("/readyz")).status).toBe(200);
    proxy.freeze();
    try {
      const [res, ms] = await timed(() => server.fetch("/readyz", { signal: AbortSignal.timeout(10_000) }));
      expect(res.status).toBe(503);
      expect(((await res.json()) as { error: { code: string } }).error.code).toBe("database_unavailable");
      expect(ms).toBeGreaterThanOrEqual(READY_TIMEOUT_MS - 50);
      expect(ms).toBeLessThan(READY_TIMEOUT_MS + 1000);
      console.info(`/readyz answered 503 in ${ms} ms while the database was silent`);
    } finally {
      proxy.thaw();
    }
    expect((await server.fetch("/readyz")).status).toBe(200);
  });
});
