// One queue mechanism for every table of work in Postgres (grading jobs, the LMS grade outbox): a worker leases
// rows for a while (`lockedBy`, `leaseUntil`), renews the lease as long as it works on them, and ends each row
// (done, or released for a retry after a backoff). A worker that dies, even by SIGKILL, simply stops renewing:
// once its lease runs out the rows are taken again, so nothing is lost, and a worker that lost its lease can no
// longer end the rows (every end checks the holder). Rows are claimed with FOR UPDATE SKIP LOCKED, so any number
// of workers in any number of processes share a table without taking the same row.
//
// A claim takes the oldest due row and more due rows of its group (the grader: jobs on the same data set, so a
// worker renders many answers on a volume it has uploaded once; the outbox: every row of one student's grade
// stream). With `exclusiveGroups`, a group is held by one worker at a time: the outbox sends a student's grades
// in order. Why not pg-boss or graphile-worker: see ARCHITECTURE.md, "The job queue".
import type pg from "pg";

/** Runs parameterized SQL: a node-postgres pool or client, or a Prisma transaction (see `prismaExecutor`). */
export interface Executor {
  query<R>(text: string, values?: readonly unknown[]): Promise<R[]>;
}

export function pgExecutor(client: pg.Pool | pg.PoolClient): Executor {
  return {
    query: async <R>(text: string, values?: readonly unknown[]) =>
      (await client.query(text, values as unknown[])).rows as R[],
  };
}

/** A Prisma client or interactive transaction as an Executor (for ends written in the caller's transaction). */
export function prismaExecutor(tx: {
  $queryRawUnsafe<T = unknown>(query: string, ...values: unknown[]): Promise<T>;
}): Executor {
  return { query: <R>(text: string, values?: readonly unknown[]) => tx.$queryRawUnsafe<R[]>(text, ...(values ?? [])) };
}

/** How one table is a queue. SQL fragments refer to the table as `t`; they are constants of the code, never input. */
export interface LeaseQueue {
  /** For logs and advisory lock keys. */
  name: string;
  /** The quoted table name, e.g. `"GradingJob"`. Its `id` is a uuid; it has `tries`, `lockedBy` and `leaseUntil`. */
  table: string;
  /** Rows that still have work to do. */
  pending: string;
  /** The quoted column of when a row may run next. */
  runAfter: string;
  /** Claim order. */
  order: string;
  /** The group key as text, of the row called `alias`. */
  group: (alias: string) => string;
  /** One worker at a time per group (and a claim takes every pending row of the group). */
  exclusiveGroups: boolean;
  /** Extra assignments when rows are claimed / released for a retry. */
  claimSet?: string;
  retrySet?: string;
  /** The quoted column that keeps the last error. */
  errorColumn: string;
  /** Rows that have used up their tries: never claimed again; `endExhausted` ends them with `exhaustSet`. */
  exhausted?: string;
  exhaustSet?: string;
}

export interface Claimed {
  id: string;
  /** Tries so far, this one included. */
  tries: number;
  group: string;
}

export interface ClaimOptions {
  leaseMs: number;
  /** Most rows in one claim (ignored with exclusive groups, which take the whole group). */
  limit?: number;
}

const unleased = `(t."leaseUntil" IS NULL OR t."leaseUntil" < now())`;
const leaseFor = (param: string) => `now() + make_interval(secs => ${param}::double precision / 1000)`;

function claimable(q: LeaseQueue): string {
  return `(${q.pending}) AND t.${q.runAfter} <= now() AND ${unleased}${q.exhausted ? ` AND NOT (${q.exhausted})` : ""}`;
}

function leaseAssignments(q: LeaseQueue): string {
  return `"lockedBy" = $1, "leaseUntil" = ${leaseFor("$2")}, tries = t.tries + 1${q.claimSet ? `, ${q.claimSet}` : ""}`;
}

/** Leases the oldest due row and up to `limit - 1` more due rows of its group; [] when nothing is due. */
export async function claim(pool: pg.Pool, q: LeaseQueue, worker: string, options: ClaimOptions): Promise<Claimed[]> {
  return q.exclusiveGroups ? claimExclusive(pool, q, worker, options) : claimBatch(pool, q, worker, options);
}

async function claimBatch(pool: pg.Pool, q: LeaseQueue, worker: string, o: ClaimOptions): Promise<Claimed[]> {
  const limit = Math.max(1, o.limit ?? 1);
  // The UPDATE repeats the lease test: a row another worker leased between this statement's snapshot and its row
  // lock is re-read under the lock (READ COMMITTED) and then fails the test, so it is never leased twice.
  const { rows } = await pool.query<Claimed>(
    `WITH head AS (
       SELECT t.id, (${q.group("t")}) AS g FROM ${q.table} t WHERE ${claimable(q)}
       ORDER BY ${q.order} LIMIT 1 FOR UPDATE SKIP LOCKED
     ), batch AS (
       SELECT t.id FROM ${q.table} t, head
       WHERE (${q.group("t")}) = head.g AND t.id <> head.id AND ${claimable(q)}
       ORDER BY ${q.order} LIMIT $3 FOR UPDATE OF t SKIP LOCKED
     )
     UPDATE ${q.table} t SET ${leaseAssignments(q)}
     WHERE t.id IN (SELECT id FROM head UNION ALL SELECT id FROM batch) AND ${unleased}
     RETURNING t.id, t.tries, (${q.group("t")}) AS "group"`,
    [worker, o.leaseMs, limit - 1],
  );
  return rows;
}

async function claimExclusive(pool: pg.Pool, q: LeaseQueue, worker: string, o: ClaimOptions): Promise<Claimed[]> {
  const client = await pool.connect();
  try {
    await client.query("BEGIN");
    // Candidates skip groups another worker holds, so a few busy groups cannot hide the rest from this claim (the
    // inner `t` is the other row, so `pending` reads it).
    const { rows: candidates } = await client.query<{ g: string }>(
      `SELECT c.g FROM (SELECT (${q.group("t")}) AS g, row_number() OVER (ORDER BY ${q.order}) AS rank
                        FROM ${q.table} t WHERE ${claimable(q)}) c
       WHERE NOT EXISTS (SELECT 1 FROM ${q.table} t WHERE (${q.group("t")}) = c.g AND (${q.pending})
                         AND t."leaseUntil" >= now() AND t."lockedBy" IS NOT NULL)
       ORDER BY c.rank LIMIT 20`,
    );
    const tried = new Set<string>();
    for (const { g } of candidates) {
      if (tried.has(g)) continue;
      tried.add(g);
      // Whoever leases a group holds this lock until its lease is committed; the statement after it takes a new
      // snapshot, so it sees any lease committed before, and two workers never lease one group at once.
      const { rows: lock } = await client.query<{ ok: boolean }>(
        "SELECT pg_try_advisory_xact_lock(hashtextextended($1, 7)) AS ok",
        [`${q.name}:${g}`],
      );
      if (!lock[0]?.ok) continue;
      // Only pending rows hold a group (the inner `t` is the other row, so `pending` reads it): a row ended with
      // its lease columns still set must not keep the rest of its group waiting until that lease runs out.
      const { rows } = await client.query<Claimed>(
        `UPDATE ${q.table} t SET ${leaseAssignments(q)}
         WHERE (${q.group("t")}) = $3 AND (${q.pending})
           AND NOT EXISTS (SELECT 1 FROM ${q.table} t WHERE (${q.group("t")}) = $3 AND (${q.pending})
                           AND t."leaseUntil" >= now() AND t."lockedBy" IS NOT NULL)
         RETURNING t.id, t.tries, (${q.group("t")}) AS "group"`,
        [worker, o.leaseMs, g],
      );
      if (rows.length > 0) {
        await client.query("COMMIT");
        return rows;
      }
    }
    await client.query("COMMIT");
    return [];
  } catch (err) {
    await client.query("ROLLBACK").catch(() => undefined);
    throw err;
  } finally {
    client.release();
  }
}

/** Extends the lease of the rows this worker still holds; returns those ids (a row missing from it was lost). */
export async function renewLease(
  pool: pg.Pool,
  q: LeaseQueue,
  ids: readonly string[],
  worker: string,
  leaseMs: number,
): Promise<string[]> {
  if (ids.length === 0) return [];
  const { rows } = await pool.query<{ id: string }>(
    `UPDATE ${q.table} t SET "leaseUntil" = ${leaseFor("$3")}
     WHERE t.id = ANY($1::uuid[]) AND t."lockedBy" = $2 AND (${q.pending}) RETURNING t.id`,
    [ids, worker, leaseMs],
  );
  return rows.map((r) => r.id);
}

/**
 * Inside the caller's transaction: locks the rows and returns the ids this worker still holds. Ending a row
 * (writing its result) must happen in that same transaction, and only for the ids returned.
 */
export async function lockHeld(tx: Executor, q: LeaseQueue, ids: readonly string[], worker: string): Promise<string[]> {
  if (ids.length === 0) return [];
  const rows = await tx.query<{ id: string }>(
    `SELECT t.id FROM ${q.table} t WHERE t.id = ANY($1::uuid[]) AND t."lockedBy" = $2 AND (${q.pending})
     FOR UPDATE`,
    [ids, worker],
  );
  return rows.map((r) => r.id);
}

/** Gives held rows back for another try after `delayMs`, keeping the error; returns the ids released. */
export async function releaseForRetry(
  tx: Executor,
  q: LeaseQueue,
  ids: readonly string[],
  worker: string,
  retry: { delayMs: number; error: string },
): Promise<string[]> {
  if (ids.length === 0) return [];
  const rows = await tx.query<{ id: string }>(
    `UPDATE ${q.table} t SET "lockedBy" = NULL, "leaseUntil" = NULL, ${q.runAfter} = ${leaseFor("$3")},
       ${q.errorColumn} = $4${q.retrySet ? `, ${q.retrySet}` : ""}
     WHERE t.id = ANY($1::uuid[]) AND t."lockedBy" = $2 AND (${q.pending}) RETURNING t.id`,
    [ids, worker, retry.delayMs, retry.error.slice(0, 1000)],
  );
  return rows.map((r) => r.id);
}

/** Gives held rows back at once, untried (a worker stopping cleanly); their try is not counted. */
export async function releaseUntried(pool: pg.Pool, q: LeaseQueue, ids: readonly string[], worker: string) {
  if (ids.length === 0) return;
  await pool.query(
    `UPDATE ${q.table} t SET "lockedBy" = NULL, "leaseUntil" = NULL, tries = GREATEST(0, t.tries - 1)
       ${q.retrySet ? `, ${q.retrySet}` : ""}
     WHERE t.id = ANY($1::uuid[]) AND t."lockedBy" = $2 AND (${q.pending})`,
    [ids, worker],
  );
}

/** Ends rows whose last try's worker died (lease run out with no tries left); returns their ids. */
export async function endExhausted(pool: pg.Pool, q: LeaseQueue): Promise<string[]> {
  if (!q.exhausted || !q.exhaustSet) return [];
  const { rows } = await pool.query<{ id: string }>(
    `UPDATE ${q.table} t SET "lockedBy" = NULL, "leaseUntil" = NULL, ${q.exhaustSet}
     WHERE t.id IN (SELECT t.id FROM ${q.table} t WHERE (${q.pending}) AND (${q.exhausted}) AND ${unleased}
                    FOR UPDATE SKIP LOCKED)
     RETURNING t.id`,
  );
  return rows.map((r) => r.id);
}

export interface BackoffPolicy {
  /** The wait before the first retry; each further failure doubles it, up to `maxMs`. */
  baseMs: number;
  maxMs: number;
}

/** The wait before retry number `tries` (1-based), with +-20% jitter so many failures do not retry in lockstep. */
export function backoffMs(tries: number, policy: BackoffPolicy, random: () => number = Math.random): number {
  const base = Math.min(policy.maxMs, policy.baseMs * 2 ** Math.max(0, tries - 1));
  return Math.round(base * (0.8 + random() * 0.4));
}

export interface Poller {
  /** Looks for work now instead of at the next poll. */
  wake(): void;
  /** Stops polling and waits for the round in progress. */
  stop(): Promise<void>;
}

/**
 * Calls `round` again at once while it reports work done (a number above 0), otherwise after `pollMs`, until
 * stopped. A round that throws is logged and tried again at the next poll.
 */
export function startPoller(options: {
  name: string;
  pollMs: number;
  round: () => Promise<number>;
  onError: (err: unknown) => void;
}): Poller {
  let stopped = false;
  let running: Promise<void> | null = null;
  let timer: NodeJS.Timeout | null = null;
  let again = false;
  const clearTimer = () => {
    if (timer) clearTimeout(timer);
    timer = null;
  };
  const schedule = (ms: number) => {
    if (stopped) return;
    clearTimer();
    timer = setTimeout(run, ms);
    timer.unref();
  };
  const report = (err: unknown) => {
    try {
      options.onError(err);
    } catch {
      // A failing error report must not stop the polling.
    }
  };
  const run = () => {
    if (stopped) return;
    if (running) {
      again = true;
      return;
    }
    // A round started by wake() replaces the poll that was due: that timer firing mid-round would run one more.
    clearTimer();
    again = false;
    running = Promise.resolve()
      .then(options.round)
      .then(
        (done) => done > 0,
        (err: unknown) => {
          report(err);
          return false;
        },
      )
      .then((busy) => {
        running = null;
        schedule(busy || again ? 0 : options.pollMs);
      });
  };
  schedule(0);
  return {
    wake: run,
    async stop() {
      stopped = true;
      clearTimer();
      await running;
    },
  };
}
