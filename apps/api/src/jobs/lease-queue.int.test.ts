// The lease queue on a real Postgres, on a scratch table of its own, apart from both of its users (the grader's
// GradingJob and the LMS grade outbox): concurrent workers in separate pools take each row once, a batch stays in
// its group, leases run out and are renewed, an exclusive group has one worker at a time while rows keep coming,
// and rows are released for a retry, untried, or ended when their last try's worker died.
import pg from "pg";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import {
  claim,
  endExhausted,
  lockHeld,
  pgExecutor,
  releaseForRetry,
  releaseUntried,
  renewLease,
  type LeaseQueue,
} from "./lease-queue.ts";

const pools: pg.Pool[] = [];
let admin: pg.Pool;

beforeAll(() => {
  admin = pool();
});
afterAll(async () => {
  for (const name of tables) await admin.query(`DROP TABLE IF EXISTS "${name}"`);
  await Promise.all(pools.map((p) => p.end()));
});

/** A pool of its own, as a worker in another process has. */
function pool(): pg.Pool {
  const p = new pg.Pool({ connectionString: inject("databaseUrl"), max: 3 });
  pools.push(p);
  return p;
}

const tables: string[] = [];

/** A fresh scratch table and the queue over it. */
async function scratch(name: string, exclusiveGroups = false): Promise<LeaseQueue> {
  tables.push(name);
  await admin.query(`DROP TABLE IF EXISTS "${name}"`);
  await admin.query(`CREATE TABLE "${name}" (
    id uuid PRIMARY KEY DEFAULT gen_random_uuid(),
    grp text NOT NULL,
    tries int NOT NULL DEFAULT 0,
    max_tries int NOT NULL DEFAULT 3,
    "lockedBy" text,
    "leaseUntil" timestamptz(3),
    "runAfter" timestamptz(3) NOT NULL DEFAULT now(),
    status text NOT NULL DEFAULT 'queued',
    err text,
    "createdAt" timestamptz(3) NOT NULL DEFAULT clock_timestamp()
  )`);
  return {
    name,
    table: `"${name}"`,
    pending: `t.status IN ('queued', 'running')`,
    runAfter: `"runAfter"`,
    order: `t."createdAt", t.id`,
    group: (t) => `${t}.grp`,
    exclusiveGroups,
    claimSet: `status = 'running'`,
    retrySet: `status = 'queued'`,
    errorColumn: `err`,
    exhausted: `t.tries >= t.max_tries`,
    exhaustSet: `status = 'failed', err = 'worker-lost'`,
  };
}

interface NewRow {
  grp: string;
  /** Milliseconds from now. */
  createdAt?: number;
  runAfter?: number;
  maxTries?: number;
}

async function insert(q: LeaseQueue, rows: NewRow[]): Promise<string[]> {
  const out: string[] = [];
  for (const r of rows) {
    const { rows: made } = await admin.query<{ id: string }>(
      `INSERT INTO ${q.table} (grp, "createdAt", "runAfter", max_tries)
       VALUES ($1, now() + make_interval(secs => $2::double precision / 1000),
               now() + make_interval(secs => $3::double precision / 1000), $4)
       RETURNING id`,
      [r.grp, r.createdAt ?? 0, r.runAfter ?? -1000, r.maxTries ?? 3],
    );
    out.push(made[0]!.id);
  }
  return out;
}

interface Row {
  id: string;
  grp: string;
  tries: number;
  lockedBy: string | null;
  leaseUntil: Date | null;
  runAfter: Date;
  status: string;
  err: string | null;
}

async function row(q: LeaseQueue, id: string): Promise<Row> {
  const { rows } = await admin.query<Row>(`SELECT * FROM ${q.table} WHERE id = $1`, [id]);
  return rows[0]!;
}

/** Ends held rows as done in one transaction, the way a worker writes a result; returns the ids it ended. */
async function finish(p: pg.Pool, q: LeaseQueue, ids: readonly string[], worker: string): Promise<string[]> {
  const client = await p.connect();
  try {
    await client.query("BEGIN");
    const held = await lockHeld(pgExecutor(client), q, ids, worker);
    await client.query(`UPDATE ${q.table} SET status = 'done' WHERE id = ANY($1::uuid[])`, [held]);
    await client.query("COMMIT");
    return held;
  } catch (err) {
    await client.query("ROLLBACK");
    throw err;
  } finally {
    client.release();
  }
}

/** `lockHeld` alone, in a transaction of its own. */
async function held(p: pg.Pool, q: LeaseQueue, ids: readonly string[], worker: string): Promise<string[]> {
  const client = await p.connect();
  try {
    await client.query("BEGIN");
    return await lockHeld(pgExecutor(client), q, ids, worker);
  } finally {
    await client.query("ROLLBACK");
    client.release();
  }
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));
const ids = (rows: readonly { id: string }[]) => rows.map((r) => r.id).sort();

describe("lease queue", () => {
  it("gives every row to exactly one of four concurrent workers", async () => {
    const q = await scratch("LeaseQueueConcurrent");
    const all = await insert(
      q,
      Array.from({ length: 400 }, (_, i) => ({ grp: `g${i % 7}` })),
    );
    const taken: string[][] = [[], [], [], []];
    // Rows a worker had claimed but no longer held when it ended them: another worker had claimed them too.
    const lost: string[] = [];
    await Promise.all(
      taken.map(async (mine, w) => {
        const p = pool();
        const worker = `worker-${w}`;
        for (let misses = 0; misses < 3;) {
          const got = await claim(p, q, worker, { leaseMs: 60_000, limit: 3 });
          if (got.length === 0) {
            misses++;
            continue;
          }
          misses = 0;
          mine.push(...got.map((g) => g.id));
          const ended = await finish(p, q, ids(got), worker);
          lost.push(...got.filter((g) => !ended.includes(g.id)).map((g) => g.id));
        }
      }),
    );
    expect(lost).toEqual([]);
    expect(taken.flat().sort()).toEqual([...all].sort());
    // Each worker got a share: the claims really ran side by side.
    for (const mine of taken) expect(mine.length).toBeGreaterThan(0);
    const { rows } = await admin.query<{ status: string; tries: number; n: number }>(
      `SELECT status, tries, count(*)::int AS n FROM ${q.table} GROUP BY 1, 2`,
    );
    expect(rows).toEqual([{ status: "done", tries: 1, n: 400 }]);
  });

  it("claims the oldest due row and more due rows of its group only, up to the limit", async () => {
    const q = await scratch("LeaseQueueBatch");
    const [notDue, a1, b1, a2, a3, a4] = await insert(q, [
      { grp: "a", createdAt: -60_000, runAfter: 60_000 },
      { grp: "a", createdAt: -50_000 },
      { grp: "b", createdAt: -40_000 },
      { grp: "a", createdAt: -30_000 },
      { grp: "a", createdAt: -20_000 },
      { grp: "a", createdAt: -10_000 },
    ]);
    const p = pool();
    const first = await claim(p, q, "w", { leaseMs: 60_000, limit: 3 });
    expect(ids(first)).toEqual([a1, a2, a3].sort());
    expect(first.every((c) => c.group === "a" && c.tries === 1)).toBe(true);
    expect(ids(await claim(p, q, "w", { leaseMs: 60_000, limit: 3 }))).toEqual([b1]);
    expect(ids(await claim(p, q, "w", { leaseMs: 60_000, limit: 3 }))).toEqual([a4]);
    expect(await claim(p, q, "w", { leaseMs: 60_000, limit: 3 })).toEqual([]);
    expect(await row(q, notDue!)).toMatchObject({ lockedBy: null, tries: 0, status: "queued" });
    expect(await row(q, a1!)).toMatchObject({ lockedBy: "w", status: "running" });
  });

  it("gives a row whose lease ran out to another worker, and the first can neither renew nor end it", async () => {
    const q = await scratch("LeaseQueueExpiry");
    const [id] = await insert(q, [{ grp: "g" }]);
    const a = pool();
    const b = pool();
    expect(ids(await claim(a, q, "A", { leaseMs: 300 }))).toEqual([id]);
    expect(await claim(b, q, "B", { leaseMs: 60_000 })).toEqual([]);
    await sleep(500);
    const again = await claim(b, q, "B", { leaseMs: 60_000 });
    expect(again).toEqual([{ id, tries: 2, group: "g" }]);
    expect(await renewLease(a, q, [id!], "A", 60_000)).toEqual([]);
    expect(await held(a, q, [id!], "A")).toEqual([]);
    expect(await releaseForRetry(pgExecutor(a), q, [id!], "A", { delayMs: 0, error: "late" })).toEqual([]);
    expect(await finish(a, q, [id!], "A")).toEqual([]);
    expect(await row(q, id!)).toMatchObject({ lockedBy: "B", status: "running", err: null });
    expect(await finish(b, q, [id!], "B")).toEqual([id]);
  });

  it("keeps a renewed row away from other workers past its first lease", async () => {
    const q = await scratch("LeaseQueueRenew");
    const [id] = await insert(q, [{ grp: "g" }]);
    const a = pool();
    const b = pool();
    expect(ids(await claim(a, q, "A", { leaseMs: 300 }))).toEqual([id]);
    const until = Date.now() + 1200;
    let tries = 0;
    while (Date.now() < until) {
      expect(await renewLease(a, q, [id!], "A", 300)).toEqual([id]);
      expect(await claim(b, q, "B", { leaseMs: 60_000 })).toEqual([]);
      tries++;
      await sleep(100);
    }
    expect(tries).toBeGreaterThan(5);
    expect(await held(a, q, [id!], "A")).toEqual([id]);
    // Not renewed any more, it goes to the next worker that asks.
    await sleep(500);
    expect(ids(await claim(b, q, "B", { leaseMs: 60_000 }))).toEqual([id]);
  });

  it("gives an exclusive group to one worker at a time while rows keep coming, and every row to someone", async () => {
    const q = await scratch("LeaseQueueExclusive", true);
    const groups = ["a", "b", "c"];
    const added: string[] = [];
    let producing = true;
    const producer = (async () => {
      for (let i = 0; i < 150; i++) {
        added.push(...(await insert(q, [{ grp: groups[i % groups.length]! }])));
        await sleep(Math.random() * 8);
      }
      producing = false;
    })();

    // Until every row is done (or 30 s, and then the last assertion fails).
    const deadline = Date.now() + 30_000;
    const working = async () =>
      Date.now() < deadline &&
      (producing || ((await admin.query(`SELECT 1 FROM ${q.table} WHERE status <> 'done'`)).rowCount ?? 0) > 0);
    // Two views of "held": what the workers know they hold, and what the table says, read again and again.
    const holders = new Map<string, string>();
    const overlaps: string[] = [];
    const monitor = (async () => {
      while (await working()) {
        const { rows } = await admin.query<{ grp: string }>(
          `SELECT grp FROM ${q.table} WHERE status IN ('queued', 'running') AND "lockedBy" IS NOT NULL
             AND "leaseUntil" >= now() GROUP BY grp HAVING count(DISTINCT "lockedBy") > 1`,
        );
        overlaps.push(...rows.map((r) => `table: ${r.grp}`));
      }
    })();
    const claimed: string[] = [];
    const workers = [0, 1, 2, 3].map(async (w) => {
      const p = pool();
      const worker = `worker-${w}`;
      let claims = 0;
      while (await working()) {
        const got = await claim(p, q, worker, { leaseMs: 60_000 });
        if (got.length === 0) {
          await sleep(2);
          continue;
        }
        claims++;
        const g = got[0]!.group;
        if (!got.every((c) => c.group === g)) overlaps.push(`claim: ${worker} got rows of several groups`);
        const other = holders.get(g);
        if (other) overlaps.push(`workers: ${g} held by ${other} and ${worker}`);
        holders.set(g, worker);
        claimed.push(...got.map((c) => c.id));
        await sleep(Math.random() * 10);
        const ended = await finish(p, q, ids(got), worker);
        if (ended.length !== got.length) overlaps.push(`end: ${worker} no longer held rows of ${g}`);
        holders.delete(g);
      }
      return claims;
    });
    const claims = await Promise.all(workers);
    await producer;
    await monitor;
    expect(overlaps).toEqual([]);
    expect(claimed.sort()).toEqual([...added].sort());
    // Several workers took part, and groups were claimed many times over as rows came in.
    expect(claims.filter((n) => n > 0).length).toBeGreaterThan(1);
    expect(claims.reduce((a, b) => a + b, 0)).toBeGreaterThan(groups.length * 5);
  });

  it("takes every pending row of an exclusive group, due or not, and not a held group", async () => {
    const q = await scratch("LeaseQueueExclusiveClaim", true);
    const [a1, a2, b1] = await insert(q, [
      { grp: "a", createdAt: -3000 },
      { grp: "a", createdAt: -2000, runAfter: 60_000 },
      { grp: "b", createdAt: -1000 },
    ]);
    const p = pool();
    expect(ids(await claim(p, q, "A", { leaseMs: 60_000 }))).toEqual([a1, a2].sort());
    const [a3] = await insert(q, [{ grp: "a", createdAt: -5000 }]);
    // a3 is the oldest due row, but its group is held: the next worker takes b.
    expect(ids(await claim(p, q, "B", { leaseMs: 60_000 }))).toEqual([b1]);
    expect(await claim(p, q, "C", { leaseMs: 60_000 })).toEqual([]);
    // Rows ended (no longer pending) no longer hold the group, even with their lease columns left set.
    await finish(p, q, [a1!, a2!], "A");
    expect(ids(await claim(p, q, "C", { leaseMs: 60_000 }))).toEqual([a3]);
  });

  it("releases a row for a retry after a delay, keeping its error", async () => {
    const q = await scratch("LeaseQueueRetry");
    const [id] = await insert(q, [{ grp: "g" }]);
    const p = pool();
    expect(ids(await claim(p, q, "A", { leaseMs: 60_000 }))).toEqual([id]);
    expect(await releaseForRetry(pgExecutor(p), q, [id!], "B", { delayMs: 0, error: "not mine" })).toEqual([]);
    expect(await releaseForRetry(pgExecutor(p), q, [id!], "A", { delayMs: 600, error: "boom" })).toEqual([id]);
    const released = await row(q, id!);
    expect(released).toMatchObject({ lockedBy: null, leaseUntil: null, status: "queued", err: "boom", tries: 1 });
    expect(await claim(p, q, "B", { leaseMs: 60_000 })).toEqual([]);
    await sleep(800);
    expect(await claim(p, q, "B", { leaseMs: 60_000 })).toEqual([{ id, tries: 2, group: "g" }]);
    expect(await row(q, id!)).toMatchObject({ err: "boom", lockedBy: "B" });
  });

  it("ends only rows with no tries left whose lease ran out", async () => {
    const q = await scratch("LeaseQueueExhausted");
    const [last, more, untried] = await insert(q, [
      { grp: "last", maxTries: 1 },
      { grp: "more", maxTries: 2 },
      { grp: "untried", maxTries: 1, runAfter: 60_000 },
    ]);
    const p = pool();
    expect(ids(await claim(p, q, "A", { leaseMs: 300 }))).toEqual([last]);
    expect(ids(await claim(p, q, "A", { leaseMs: 300 }))).toEqual([more]);
    expect(await endExhausted(p, q)).toEqual([]);
    await sleep(500);
    // Its last try's worker is gone: never claimed again, and ended.
    expect(ids(await claim(p, q, "B", { leaseMs: 60_000, limit: 5 }))).toEqual([more]);
    expect(await endExhausted(p, q)).toEqual([last]);
    expect(await row(q, last!)).toMatchObject({ status: "failed", err: "worker-lost", lockedBy: null });
    expect(await row(q, more!)).toMatchObject({ status: "running", lockedBy: "B", tries: 2 });
    expect(await row(q, untried!)).toMatchObject({ status: "queued", tries: 0 });
    expect(await endExhausted(p, q)).toEqual([]);
  });

  it("gives rows back untried without counting the try", async () => {
    const q = await scratch("LeaseQueueUntried");
    const [id] = await insert(q, [{ grp: "g" }]);
    const p = pool();
    expect(await claim(p, q, "A", { leaseMs: 60_000 })).toEqual([{ id, tries: 1, group: "g" }]);
    await releaseUntried(p, q, [id!], "B");
    expect(await row(q, id!)).toMatchObject({ lockedBy: "A", tries: 1 });
    await releaseUntried(p, q, [id!], "A");
    expect(await row(q, id!)).toMatchObject({ lockedBy: null, leaseUntil: null, status: "queued", tries: 0 });
    expect(await claim(p, q, "B", { leaseMs: 60_000 })).toEqual([{ id, tries: 1, group: "g" }]);
  });
});
