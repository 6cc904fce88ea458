// A failover or an idle-connection killer drops every connection of every process at once. Here Postgres itself
// does it (pg_terminate_backend of every backend of the database but this test's own), several times, to a real
// API process under load and to a grading worker process, and once more while both are idle. Both processes must
// live on; the requests caught in flight answer 503 with Retry-After (never 500); the next ones succeed on new
// connections, without a restart.
import { spawn } from "node:child_process";
import { fileURLToPath } from "node:url";
import pg from "pg";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { startChildServer, type ChildServer } from "../testing/child-server.ts";
import { waitFor } from "../testing/wait.ts";

const WORKER = fileURLToPath(new URL("../grading/worker-main.ts", import.meta.url));
const ROOT = fileURLToPath(new URL("../../../../", import.meta.url));
const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

let api: ChildServer;
let worker: { exited: Promise<number | null>; exitCode: () => number | null; kill: () => void; output: () => string };
let admin: pg.Client;
let cookie = "";
let placementId = "";
let attemptId = "";
// Two options of each of three single-choice questions of the paper quiz; each load loop saves its own question,
// so versions only ever rise and every save is accepted.
const OPTIONS: Record<string, [string, string]> = {
  q2: ["a", "b"],
  q7: ["sampling", "extraction"],
  q13: ["raycasting", "marching-cubes"],
};
const versions: Record<string, number> = { q2: 0, q7: 0, q13: 0 };

/** Drops every connection to the database but this test's own (and `spare`'s, a lock that must outlive them). */
async function terminateAll(spare?: pg.Client): Promise<number> {
  const keep = spare ? (await spare.query<{ pid: number }>("SELECT pg_backend_pid() AS pid")).rows[0]!.pid : 0;
  const { rows } = await admin.query<{ n: number }>(
    `SELECT count(pg_terminate_backend(pid))::int AS n FROM pg_stat_activity
     WHERE datname = current_database() AND pid <> pg_backend_pid() AND pid <> $1`,
    [keep],
  );
  return rows[0]?.n ?? 0;
}

async function call(method: string, path: string, body?: unknown, as = cookie) {
  const res = await fetch(`${api.url}${path}`, {
    method,
    headers: { cookie: as, ...(body !== undefined && { "content-type": "application/json" }) },
    ...(body !== undefined && { body: JSON.stringify(body) }),
  });
  const text = await res.text();
  return { status: res.status, retryAfter: res.headers.get("retry-after"), text };
}

const save = (question = "q2") => {
  const version = ++versions[question]!;
  return call("PUT", `/api/attempts/${attemptId}/answers/${question}`, {
    version,
    value: { kind: "single-choice", optionId: OPTIONS[question]![version % 2] },
  });
};

/** One round of each kind of request: the plain pool (save), Prisma (placement, attempt). */
const round = (question = "q2") =>
  Promise.all([
    save(question),
    call("GET", `/api/placements/${placementId}`),
    call("GET", `/api/attempts/${attemptId}`),
  ]);

async function signIn(name: string, role: "student" | "ta"): Promise<string> {
  const res = await fetch(`${api.url}/api/dev/sign-in`, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify({ name, role }),
  });
  return (res.headers.get("set-cookie") ?? "").split(";")[0] ?? "";
}

/** Holds the attempt's row lock from a connection of the test's own, until the test ends it. */
async function lockAttempt(id: string): Promise<pg.Client> {
  const locker = new pg.Client({ connectionString: inject("databaseUrl") });
  locker.on("error", () => undefined);
  await locker.connect();
  await locker.query("BEGIN");
  await locker.query(`SELECT 1 FROM "Attempt" WHERE id = $1::uuid FOR UPDATE`, [id]);
  return locker;
}

async function waitingForLocks(n: number): Promise<void> {
  await waitFor(`${n} requests to wait for the lock`, async () => {
    const { rows } = await admin.query<{ n: number }>(
      `SELECT count(*)::int AS n FROM pg_stat_activity
       WHERE application_name = 'vv-api-dropped' AND wait_event_type = 'Lock'`,
    );
    return rows[0]!.n >= n;
  });
}

beforeAll(async () => {
  const url = inject("databaseUrl");
  admin = new pg.Client({ connectionString: url });
  await admin.connect();
  // Saves wait for a lock held below for long enough that the termination, not the lock timeout, ends them.
  api = await startChildServer({ DATABASE_URL: url, DB_SAVE_LOCK_TIMEOUT_MS: "20000", PGAPPNAME: "vv-api-dropped" });
  cookie = await signIn("Dropped Connection Student", "student");
  const placements = JSON.parse((await call("GET", "/api/placements")).text) as { placements: { id: string }[] };
  placementId = placements.placements[0]!.id;
  const started = JSON.parse((await call("POST", `/api/placements/${placementId}/attempts`)).text) as {
    attempt: { id: string };
  };
  attemptId = started.attempt.id;

  const child = spawn(process.execPath, ["--import", "tsx", WORKER], {
    cwd: ROOT,
    env: {
      ...process.env,
      DATABASE_URL: url,
      NODE_ENV: "test",
      LOG_LEVEL: "warn",
      GRADER_POLL_MS: "100",
      PGAPPNAME: "vv-grader-dropped",
    },
    stdio: ["ignore", "pipe", "pipe"],
  });
  let out = "";
  child.stdout.on("data", (d: Buffer) => (out += d.toString()));
  child.stderr.on("data", (d: Buffer) => (out += d.toString()));
  worker = {
    exited: new Promise((resolve) => child.on("exit", (code) => resolve(code))),
    exitCode: () => child.exitCode,
    kill: () => child.kill("SIGKILL"),
    output: () => out,
  };
  await waitFor("the grading worker to poll", () => backendsOf("vv-grader-dropped").then((pids) => pids.length > 0));
});

afterAll(async () => {
  worker?.kill();
  api?.process.kill("SIGKILL");
  await admin?.end();
});

async function backendsOf(app: string): Promise<number[]> {
  const { rows } = await admin.query<{ pid: number }>(
    "SELECT pid FROM pg_stat_activity WHERE datname = current_database() AND application_name = $1",
    [app],
  );
  return rows.map((r) => r.pid);
}

function expectAlive() {
  expect(api.process.exitCode, api.stderr()).toBeNull();
  expect(worker.exitCode(), worker.output()).toBeNull();
}

describe("every connection dropped at once", () => {
  it("fails the requests in flight with 503 and Retry-After, and nothing else", async () => {
    expect((await save()).status).toBe(200);
    // Requests held inside Postgres (waiting for the attempt's row lock) are certainly in flight when their
    // connections are dropped.
    const locker = await lockAttempt(attemptId);
    let results: Awaited<ReturnType<typeof save>>[];
    let ms: number;
    try {
      const held = [save("q2"), save("q7"), save("q13")];
      await waitingForLocks(3);
      const dropped = Date.now();
      // The lock is held until the waiting saves have answered: none of them may get it first.
      expect(await terminateAll(locker)).toBeGreaterThan(0);
      results = await Promise.all(held);
      ms = Date.now() - dropped;
    } finally {
      await locker.end().catch(() => undefined);
    }
    expect(results.map((r) => r.status)).toEqual([503, 503, 503]);
    expect(results.map((r) => r.retryAfter)).toEqual(["2", "2", "2"]);
    expect(JSON.parse(results[0]!.text)).toMatchObject({ error: { code: "database_unavailable" } });
    expect(ms).toBeLessThan(2000);
    console.info(`in-flight saves answered 503 ${ms} ms after their connections were dropped`);
    expectAlive();
  });

  it("survives repeated drops under load and answers the next requests on new connections", async () => {
    const statuses: number[] = [];
    let loading = true;
    const load = Promise.all(
      ["q2", "q7", "q13"].map(async (question) => {
        while (loading) for (const r of await round(question)) statuses.push(r.status);
      }),
    );
    for (let i = 0; i < 4; i++) {
      await sleep(300);
      await terminateAll();
    }
    await sleep(300);
    loading = false;
    await load;
    expectAlive();
    expect(statuses.length).toBeGreaterThan(20);
    expect(new Set(statuses.filter((s) => s !== 200 && s !== 503))).toEqual(new Set());

    const unavailable = statuses.filter((s) => s === 503).length;
    console.info(`under 4 drops in 1.5 s: ${statuses.length} replies, ${unavailable} of them 503, none 500`);
    const recovered = Date.now();
    await waitFor("a request to succeed after the drops", async () => (await round()).every((r) => r.status === 200));
    console.info(`every kind of request succeeded again ${Date.now() - recovered} ms after the last drop`);
    for (let i = 0; i < 5; i++) expect((await round()).map((r) => r.status)).toEqual([200, 200, 200]);
  });

  it("gives back the connections of transactions caught by a drop, so Prisma never runs out of them", async () => {
    // A TA scores a submitted attempt: each score is an interactive transaction, held here by the attempt's row lock,
    // as many as the Prisma pool has connections (DB_POOL_SIZE, 10).
    const ta = await signIn("Dropped Connection TA", "ta");
    const student = await signIn("Dropped Connection Submitter", "student");
    const other = JSON.parse(
      (await call("POST", `/api/placements/${placementId}/attempts`, undefined, student)).text,
    ) as {
      attempt: { id: string };
    };
    const submitted = other.attempt.id;
    expect((await call("POST", `/api/attempts/${submitted}/submit`, undefined, student)).status).toBe(200);
    const score = (points: number) => call("PUT", `/api/attempts/${submitted}/scores/q1`, { points }, ta);
    for (let drop = 0; drop < 2; drop++) {
      const locker = await lockAttempt(submitted);
      try {
        const held = Array.from({ length: 10 }, (_, i) => score(i));
        await waitingForLocks(10);
        await terminateAll(locker);
        expect((await Promise.all(held)).map((r) => r.status)).toEqual(Array(10).fill(503));
      } finally {
        await locker.end().catch(() => undefined);
      }
      await sleep(200);
      // Every connection of the pool is free again: transactions and plain queries go through.
      const [scores, others] = await Promise.all([
        Promise.all(Array.from({ length: 12 }, (_, i) => score(50 + i))),
        round(),
      ]);
      expect([...scores, ...others].map((r) => r.status)).toEqual(Array(15).fill(200));
    }
    expectAlive();
  });

  it("survives a drop while idle, API and grading worker alike, and both use the database again", async () => {
    await sleep(500);
    const before = new Set([...(await backendsOf("vv-api-dropped")), ...(await backendsOf("vv-grader-dropped"))]);
    expect(await terminateAll()).toBeGreaterThan(0);
    await sleep(500);
    expectAlive();
    for (let i = 0; i < 3; i++) expect((await round()).map((r) => r.status)).toEqual([200, 200, 200]);
    // The worker keeps polling its queue, on a connection it opened after the drop.
    await waitFor("the grading worker to poll on a new connection", async () =>
      (await backendsOf("vv-grader-dropped")).some((pid) => !before.has(pid)),
    );
    expectAlive();
  });
});
