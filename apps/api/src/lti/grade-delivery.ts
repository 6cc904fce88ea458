// Grade passback from the outbox (AGS 2.0 section 3.4). Submits, releases and score changes write GradeOutbox rows
// in their own transactions (quiz/submit.ts, quiz/grading.ts); this worker sends them. The outbox is a queue of
// jobs/lease-queue.ts: the rows of one placement and student form a stream (the queue's group), and a worker leases
// a whole stream, so one worker at a time sends a student's grades, in order, and several API processes can run
// workers side by side. The lease is renewed while the LMS is called and no database transaction stays open during
// the HTTP calls; one short transaction then checks the lease is still held and writes the outcome. Only the newest
// row of a stream is sent (older ones are superseded: the LMS wants the current grade), and not even that when the
// LMS already holds exactly that grade. Each score's timestamp is later than the last one sent for the stream,
// because a platform refuses or ignores a score that is not newer than the one it has. A failure keeps every row,
// with its error, for a retry after an exponential backoff; nothing is ever dropped. Each outcome is a
// LtiGradeDelivery row the instructor sees.
import { randomUUID } from "node:crypto";
import { hostname } from "node:os";
import type pg from "pg";
import { sql, type Db } from "../db/client.ts";
import {
  backoffMs,
  claim,
  lockHeld,
  pgExecutor,
  releaseForRetry,
  renewLease,
  startPoller,
  type Claimed,
  type LeaseQueue,
} from "../jobs/lease-queue.ts";
import type { Logger } from "../logger.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { ensureLineItem, postScore, type Score } from "./services/ags.ts";
import { ServiceError } from "./services/token.ts";

export interface DeliveryOptions {
  /** The first retry waits this long; each further failure doubles it, up to `retryMaxMs`. */
  retryBaseMs: number;
  retryMaxMs: number;
  /** How long a claim on a stream lasts unless renewed (default `LEASE_MS`). */
  leaseMs?: number;
}

export const DEFAULT_DELIVERY: DeliveryOptions = { retryBaseMs: 10_000, retryMaxMs: 60 * 60 * 1000 };

/** Streams per round of the worker; a round that reaches it runs again at once. */
const MAX_STREAMS = 50;

/**
 * A stream's lease, renewed every third of it while the LMS is called. One delivery can chain many calls of up to
 * 15 s each (services/token.ts: a token, a 401 and a new token, line item pages) and wait for the line item lock of
 * services/ags.ts, so no fixed lease would surely outlast it; a renewed short one does, and a stream whose worker
 * died is taken again within a minute.
 */
export const LEASE_MS = 60_000;

/** The outbox as a lease queue: due rows of LTI placements, one stream per (placement, student), retried forever. */
export const GRADE_OUTBOX: LeaseQueue = {
  name: "grade-outbox",
  table: `"GradeOutbox"`,
  // A placement in a course no platform launched (the demo course) has no LMS to send to.
  pending: `t."deliveredAt" IS NULL AND EXISTS (SELECT 1 FROM "ResourceLink" r JOIN "LtiContext" c
              ON c."courseId" = r."courseId" WHERE r.id = t."resourceLinkId")`,
  runAfter: `"nextAttemptAt"`,
  order: `t."nextAttemptAt", t."createdAt", t.id`,
  group: (t) => `${t}."resourceLinkId"::text || ':' || ${t}."userId"::text`,
  exclusiveGroups: true,
  errorColumn: `"lastError"`,
};

interface OutboxRow {
  id: string;
  resourceLinkId: string;
  userId: string;
  attemptId: string;
  scoreGiven: number | null;
  scoreMaximum: number;
  activityProgress: string;
  gradingProgress: string;
  createdAt: Date;
  nextAttemptAt: Date;
}

type Payload = Pick<OutboxRow, "scoreGiven" | "scoreMaximum" | "activityProgress" | "gradingProgress">;

export interface DeliveryTally {
  sent: number;
  unchanged: number;
  failed: number;
}

/** Delivers due streams until none is left (or `maxStreams`, or `stopping()`); returns what happened. */
export async function deliverDueGrades(
  db: Db,
  log: Logger,
  options: DeliveryOptions = DEFAULT_DELIVERY,
  run: { maxStreams?: number; stopping?: () => boolean } = {},
): Promise<DeliveryTally> {
  const tally: DeliveryTally = { sent: 0, unchanged: 0, failed: 0 };
  const worker = `grade-delivery:${hostname()}:${process.pid}:${randomUUID()}`;
  const leaseMs = options.leaseMs ?? LEASE_MS;
  for (let n = 0; n < (run.maxStreams ?? MAX_STREAMS) && !run.stopping?.(); n++) {
    const claimed = await claim(sql(db), GRADE_OUTBOX, worker, { leaseMs });
    if (claimed.length === 0) break;
    const renewal = setInterval(() => {
      renewLease(sql(db), GRADE_OUTBOX, ids(claimed), worker, leaseMs).catch((err: unknown) =>
        log.warn({ err }, "could not renew the lease on a grade stream"),
      );
    }, leaseMs / 3);
    renewal.unref();
    try {
      const outcome = await deliverStream(db, log, options, worker, claimed);
      if (outcome) tally[outcome]++;
    } finally {
      clearInterval(renewal);
    }
  }
  return tally;
}

const ids = (rows: readonly { id: string }[]) => rows.map((r) => r.id);

const samePayload = (a: Payload, b: Payload) =>
  a.scoreGiven === b.scoreGiven &&
  a.scoreMaximum === b.scoreMaximum &&
  a.activityProgress === b.activityProgress &&
  a.gradingProgress === b.gradingProgress;

/** Sends a leased stream's newest row and writes the outcome; null when the lease was lost meanwhile. */
async function deliverStream(
  db: Db,
  log: Logger,
  options: DeliveryOptions,
  worker: string,
  claimed: Claimed[],
): Promise<keyof DeliveryTally | null> {
  const pool = sql(db);
  const { rows } = await pool.query<OutboxRow>(
    `SELECT id, "resourceLinkId", "userId", "attemptId", "scoreGiven", "scoreMaximum", "activityProgress",
            "gradingProgress", "createdAt", "nextAttemptAt"
     FROM "GradeOutbox" WHERE id = ANY($1::uuid[]) ORDER BY "createdAt", id`,
    [ids(claimed)],
  );
  const latest = rows.at(-1);
  if (!latest) return null;
  const { rows: last } = await pool.query<Payload & { timestamp: Date | null }>(
    `SELECT "scoreGiven", "scoreMaximum", "activityProgress", "gradingProgress", "timestamp" FROM "LtiDeliveredScore"
     WHERE "resourceLinkId" = $1 AND "userId" = $2`,
    [latest.resourceLinkId, latest.userId],
  );
  if (last[0] && samePayload(last[0], latest)) {
    const ended = await endStream(pool, worker, rows, async (tx, held) => {
      await markDelivered(tx, held, latest.id);
      await record(tx, latest.id, "unchanged", null, "The LMS already has this grade; not sent again.", null);
    });
    return ended ? "unchanged" : lost(log, latest);
  }

  const tries = Math.max(...claimed.map((c) => c.tries));
  const timestamp = scoreTimestamp(latest.createdAt, last[0]?.timestamp ?? null, tries);
  let lineItemUrl: string | null = null;
  let status: number;
  try {
    const target = await deliveryTarget(db, latest);
    lineItemUrl = await ensureLineItem(db, target.platform, target.services);
    const score: Score = {
      userId: target.subject,
      timestamp: timestamp.toISOString(),
      activityProgress: latest.activityProgress as Score["activityProgress"],
      gradingProgress: latest.gradingProgress as Score["gradingProgress"],
      ...(latest.scoreGiven !== null && { scoreGiven: latest.scoreGiven, scoreMaximum: latest.scoreMaximum }),
    };
    status = await postScore(db, target.platform, lineItemUrl, score);
  } catch (err) {
    const failedStatus = err instanceof ServiceError ? err.status : null;
    const message = (err instanceof Error ? err.message : String(err)).slice(0, 1000);
    if (!(err instanceof ServiceError)) log.error({ err, outboxId: latest.id }, "grade delivery failed unexpectedly");
    else log.warn({ outboxId: latest.id, status: failedStatus, message }, "grade delivery failed; will retry");
    // A line item the LMS no longer knows (deleted in its gradebook) is found or made again on the next try.
    if (failedStatus === 404 && lineItemUrl)
      await db.ltiResourceLinkServices.updateMany({
        where: { resourceLinkId: latest.resourceLinkId, lineItemUrl },
        data: { lineItemUrl: null },
      });
    const delayMs = backoffMs(tries, { baseMs: options.retryBaseMs, maxMs: options.retryMaxMs });
    const ended = await endStream(pool, worker, rows, async (tx, held) => {
      // "Retry now" pressed while this try was under way: the next try is due at once, as asked.
      const asked = await retryAskedFor(tx, rows);
      await releaseForRetry(pgExecutor(tx), GRADE_OUTBOX, held, worker, {
        delayMs: asked ? 0 : delayMs,
        error: message,
      });
      await record(tx, latest.id, "failed", failedStatus, message, lineItemUrl);
    });
    return ended ? "failed" : lost(log, latest);
  }

  const ended = await endStream(pool, worker, rows, async (tx, held) => {
    await markDelivered(tx, held, latest.id);
    await record(tx, latest.id, "sent", status, "", lineItemUrl);
    await tx.query(
      `INSERT INTO "LtiDeliveredScore" ("resourceLinkId", "userId", "scoreGiven", "scoreMaximum", "activityProgress",
                                        "gradingProgress", "deliveredAt", "timestamp")
       VALUES ($1, $2, $3, $4, $5, $6, now(), $7)
       ON CONFLICT ("resourceLinkId", "userId") DO UPDATE SET "scoreGiven" = EXCLUDED."scoreGiven",
         "scoreMaximum" = EXCLUDED."scoreMaximum", "activityProgress" = EXCLUDED."activityProgress",
         "gradingProgress" = EXCLUDED."gradingProgress", "deliveredAt" = EXCLUDED."deliveredAt",
         "timestamp" = EXCLUDED."timestamp"`,
      [
        latest.resourceLinkId,
        latest.userId,
        latest.scoreGiven,
        latest.scoreMaximum,
        latest.activityProgress,
        latest.gradingProgress,
        timestamp,
      ],
    );
  });
  return ended ? "sent" : lost(log, latest);
}

/**
 * The AGS timestamp of a stream's score: its row's time, but always after the last one the LMS accepted (rows
 * written in one transaction share `createdAt`), plus a millisecond per earlier try of the stream, so that a
 * resend after a try whose answer was lost (the worker died before writing it) is newer than what that try sent.
 */
function scoreTimestamp(createdAt: Date, lastSent: Date | null, tries: number): Date {
  const after = lastSent ? lastSent.getTime() + 1 : -Infinity;
  return new Date(Math.max(createdAt.getTime(), after) + Math.max(0, tries - 1));
}

/**
 * Runs `end` in one short transaction if this worker still holds the stream's newest row; `held` are the rows it
 * still holds (a row may have gone with its attempt). Returns false when the stream was lost to another worker.
 */
async function endStream(
  pool: pg.Pool,
  worker: string,
  rows: OutboxRow[],
  end: (tx: pg.PoolClient, held: string[]) => Promise<void>,
): Promise<boolean> {
  const client = await pool.connect();
  try {
    await client.query("BEGIN");
    const held = await lockHeld(pgExecutor(client), GRADE_OUTBOX, ids(rows), worker);
    if (!held.includes(rows.at(-1)!.id)) {
      await client.query("ROLLBACK");
      return false;
    }
    await end(client, held);
    await client.query("COMMIT");
    return true;
  } catch (err) {
    await client.query("ROLLBACK").catch(() => undefined);
    throw err;
  } finally {
    client.release();
  }
}

function lost(log: Logger, latest: OutboxRow): null {
  log.warn({ outboxId: latest.id }, "lost the lease on a grade stream while sending; another worker has it now");
  return null;
}

async function markDelivered(tx: pg.PoolClient, held: string[], latestId: string): Promise<void> {
  await tx.query(
    `UPDATE "GradeOutbox" SET "deliveredAt" = now(), "lastError" = NULL, "lockedBy" = NULL, "leaseUntil" = NULL
     WHERE id = ANY($1::uuid[])`,
    [held],
  );
  for (const id of held)
    if (id !== latestId) await record(tx, id, "superseded", null, "A newer grade of this student replaced it.", null);
}

/** Whether "retry now" (deliveries.ts `retryNow`) moved any of the rows' next try since they were read. */
async function retryAskedFor(tx: pg.PoolClient, rows: OutboxRow[]): Promise<boolean> {
  const { rows: now } = await tx.query<{ id: string; nextAttemptAt: Date }>(
    `SELECT id, "nextAttemptAt" FROM "GradeOutbox" WHERE id = ANY($1::uuid[])`,
    [ids(rows)],
  );
  const before = new Map(rows.map((r) => [r.id, r.nextAttemptAt.getTime()]));
  return now.some((r) => before.has(r.id) && before.get(r.id) !== r.nextAttemptAt.getTime());
}

function record(
  tx: pg.PoolClient,
  outboxId: string,
  outcome: "sent" | "unchanged" | "superseded" | "failed",
  httpStatus: number | null,
  message: string,
  lineItemUrl: string | null,
) {
  return tx.query(
    `INSERT INTO "LtiGradeDelivery" (id, "outboxId", outcome, "httpStatus", message, "lineItemUrl")
     VALUES (gen_random_uuid(), $1, $2::"LtiDeliveryOutcome", $3, $4, $5)`,
    [outboxId, outcome, httpStatus, message, lineItemUrl],
  );
}

interface Target {
  subject: string;
  platform: { id: string; clientId: string; tokenUrl: string; tokenAudience: string | null };
  services: Parameters<typeof ensureLineItem>[2];
}

async function deliveryTarget(db: Db, row: OutboxRow): Promise<Target> {
  const placement = await db.resourceLink.findUniqueOrThrow({
    where: { id: row.resourceLinkId },
    include: {
      ltiServices: true,
      course: { include: { ltiContext: { include: { deployment: { include: { platform: true } } } } } },
    },
  });
  const platform = placement.course.ltiContext?.deployment.platform;
  if (!platform) throw new ServiceError("this course's LMS registration was removed");
  const user = await db.user.findUniqueOrThrow({
    where: { id: row.userId },
    select: { subject: true, issuer: true, clientId: true },
  });
  // A `sub` means this person only to the registration it came through: another registration of the same issuer
  // must never receive it.
  const fromPlatform = (who: { issuer: string; clientId: string }) =>
    who.issuer === platform.issuer && who.clientId === platform.clientId;
  if (!fromPlatform(placement.course) || !fromPlatform(user))
    throw new ServiceError("this student did not come from the course's LMS registration");
  let scoreMaximum = row.scoreMaximum;
  if (placement.quizId)
    scoreMaximum = (await quizVersion(db, await currentQuizVersionId(db, placement.quizId))).maxScore;
  const services = placement.ltiServices;
  return {
    subject: user.subject,
    platform: {
      id: platform.id,
      clientId: platform.clientId,
      tokenUrl: platform.tokenUrl,
      tokenAudience: platform.tokenAudience,
    },
    services: {
      placementId: placement.id,
      resourceLinkId: placement.resourceLinkId,
      title: placement.title,
      quizId: placement.quizId ?? "",
      scoreMaximum,
      lineItemsUrl: services?.lineItemsUrl ?? null,
      lineItemUrl: services?.lineItemUrl ?? null,
      scopes: services?.scopes ?? [],
    },
  };
}

export interface GradeDeliveryWorker {
  /** Looks for work now instead of at the next poll. */
  wake(): void;
  /** Stops after the stream being sent, if any. */
  stop(): Promise<void>;
}

/** Polls the outbox every `pollMs` (and whenever woken, and at once while there is work) until stopped. */
export function startGradeDelivery(
  db: Db,
  log: Logger,
  options: DeliveryOptions & { pollMs?: number } = DEFAULT_DELIVERY,
): GradeDeliveryWorker {
  let stopping = false;
  const poller = startPoller({
    name: GRADE_OUTBOX.name,
    pollMs: options.pollMs ?? 2000,
    round: async () => {
      const t = await deliverDueGrades(db, log, options, { stopping: () => stopping });
      const done = t.sent + t.failed + t.unchanged;
      if (done > 0) log.info(t, "grade deliveries");
      // A round ends when nothing is due (failed streams wait out their backoff), unless it reached its limit.
      return done >= MAX_STREAMS ? done : 0;
    },
    onError: (err) => log.error({ err }, "the grade delivery worker failed; it will try again"),
  });
  return {
    wake: () => poller.wake(),
    async stop() {
      stopping = true;
      await poller.stop();
    },
  };
}
