// Load-balancer probes. /healthz: the process is alive and serving. /readyz: the database answers and every
// committed migration is applied, so this instance may take traffic. A database that does not answer within
// READY_TIMEOUT_MS is not ready: a hung connection (a partition, a server that stopped answering) must turn the probe
// red with an answer, not leave it hanging until the load balancer gives up on its own.
import { Router } from "express";
import type { AppContext } from "../context.ts";
import { pendingMigrations } from "../db/migrations.ts";

/** Below the common probe timeouts of load balancers (a few seconds). */
export const READY_TIMEOUT_MS = 2000;

class ReadyTimeout extends Error {}

function within<T>(work: Promise<T>, ms: number): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  const late = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new ReadyTimeout(`no answer within ${ms} ms`)), ms);
  });
  return Promise.race([work, late]).finally(() => clearTimeout(timer));
}

export function healthRoutes(ctx: AppContext): Router {
  const router = Router();
  router.get("/healthz", (_req, res) => {
    res.json({ status: "ok" });
  });
  router.get("/readyz", async (_req, res) => {
    if (!ctx.hasDb) {
      res.status(503).json({ error: { code: "starting", message: "The database is not ready yet." } });
      return;
    }
    try {
      const pending = await within(pendingMigrations(ctx.db()), READY_TIMEOUT_MS);
      if (pending.length > 0) {
        res
          .status(503)
          .json({ error: { code: "migrations_pending", message: `Migrations not applied: ${pending.join(", ")}.` } });
        return;
      }
      res.json({ status: "ready" });
    } catch (err) {
      ctx.log.warn({ err }, "readiness check failed");
      const message =
        err instanceof ReadyTimeout
          ? `The database did not answer within ${READY_TIMEOUT_MS} ms.`
          : "The database does not answer.";
      res.status(503).json({ error: { code: "database_unavailable", message } });
    }
  });
  return router;
}
