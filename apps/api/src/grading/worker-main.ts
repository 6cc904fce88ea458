// `npm run grader`: one grading worker process on DATABASE_URL, with one long-lived Chromium for its renders. Run
// as many as the machines allow, on any number of machines, all on one Postgres. `npm start` runs GRADER_WORKERS of
// these beside the API (grading/supervisor.ts). SIGTERM or SIGINT finish the job in hand and give the rest back.
import { randomBytes } from "node:crypto";
import { hostname } from "node:os";
import { exitWithMessage, loadConfigOrExit } from "../config.ts";
import { closeDb, createDb, dbOptionsOf } from "../db/client.ts";
import { assertReachable } from "../db/connect.ts";
import { applyMigrations, pendingMigrationsAt } from "../db/migrations.ts";
import { createLogger } from "../logger.ts";
import { courseVolumesRoot } from "../course-volumes/service.ts";
import { createGradingRenderer } from "./render-pool-renderer.ts";
import { registerWorker } from "./worker-registry.ts";
import { startGradingWorker } from "./worker.ts";

const config = loadConfigOrExit();
const url = config.DATABASE_URL;
if (!url)
  exitWithMessage(
    "Configuration error: the grading worker needs DATABASE_URL (the database the API uses). `npm start` without it runs its own workers on the embedded database (GRADER_WORKERS).",
  );

const workerId = `${hostname()}:${process.pid}:${randomBytes(3).toString("hex")}`;
const log = createLogger(config.LOG_LEVEL).child({ worker: workerId });

try {
  await assertReachable(url, config.DB_CONNECT_TIMEOUT_MS);
  // Another process may be applying them right now; Prisma's advisory lock makes that safe.
  if ((await pendingMigrationsAt(url)).length > 0) await applyMigrations(url);
} catch (err) {
  exitWithMessage(err instanceof Error ? err.message : String(err));
}

const db = createDb(url, dbOptionsOf(config, log, 4));
const renderer = createGradingRenderer({
  size: config.GRADER_RENDER_SIZE,
  timeoutMs: config.GRADER_RENDER_TIMEOUT_SECONDS * 1000,
  datasetsRoot: config.DATASETS_ROOT,
  courseVolumesRoot: courseVolumesRoot(config),
});
const worker = startGradingWorker({
  db,
  log,
  renderer,
  workerId,
  size: config.GRADER_RENDER_SIZE,
  leaseMs: config.GRADER_LEASE_SECONDS * 1000,
  batch: config.GRADER_BATCH,
  pollMs: config.GRADER_POLL_MS,
  retry: { baseMs: config.GRADER_RETRY_MS, maxMs: 10 * 60_000 },
});
const registry = await registerWorker(db, workerId, () => worker.tally);
// The poller's timers do not hold the process open (the API runs the same loop), and between two polls a worker may
// hold nothing else: no connection after Postgres dropped them all, no browser while idle. Without this the worker
// would end, silently and with status 0, at the first failover or idle-connection kill.
const keepAlive = setInterval(() => undefined, 60_000);
log.info({ size: config.GRADER_RENDER_SIZE, batch: config.GRADER_BATCH }, "grading worker ready");

let stopping = false;
async function stop(signal: string) {
  if (stopping) return;
  stopping = true;
  clearInterval(keepAlive);
  log.info({ signal, tally: worker.tally }, "grading worker stopping");
  await worker.stop();
  await registry.stop();
  await renderer.close().catch(() => undefined);
  await closeDb(db).catch(() => undefined);
  process.exit(0);
}
process.on("SIGINT", () => void stop("SIGINT"));
process.on("SIGTERM", () => void stop("SIGTERM"));

// Started by an API process (supervisor.ts): leave when it is gone, even if it was killed without a word.
const parent = Number(process.env.VV_GRADER_PARENT_PID);
if (parent > 0) {
  setInterval(() => {
    try {
      process.kill(parent, 0);
    } catch {
      void stop("parent gone");
    }
  }, 2000).unref();
}
