// What LTI needs running beside the HTTP server: the tool key made on first start, the grade delivery worker,
// and the clean-up of logins that were never completed.
import type { Db } from "../db/client.ts";
import type { Logger } from "../logger.ts";
import { DEFAULT_DELIVERY, startGradeDelivery, type GradeDeliveryWorker } from "./grade-delivery.ts";
import { ensureToolKey, sealToolKeys, useKeyEncryption } from "./keys.ts";
import { deleteStaleLogins } from "./login.ts";

const workers = new WeakMap<Db, GradeDeliveryWorker>();

/** Asks the delivery worker of this process to look at the outbox now (after a "retry now"). */
export function wakeGradeDelivery(db: Db): void {
  workers.get(db)?.wake();
}

export async function startLti(
  db: Db,
  log: Logger,
  options: { retryBaseMs?: number | undefined; keyEncryptionKey?: Buffer | null } = {},
): Promise<{ stop(): Promise<void> }> {
  useKeyEncryption(db, options.keyEncryptionKey ?? null);
  const sealed = await sealToolKeys(db);
  if (sealed > 0)
    log.info({ sealed }, "encrypted the tool's private keys stored before LTI_KEY_ENCRYPTION_KEY was set");
  await ensureToolKey(db);
  const worker = startGradeDelivery(db, log, {
    ...DEFAULT_DELIVERY,
    ...(options.retryBaseMs !== undefined && { retryBaseMs: options.retryBaseMs }),
    pollMs: 1000,
  });
  workers.set(db, worker);
  const cleanup = setInterval(
    () => {
      deleteStaleLogins(db).catch((err: unknown) => log.warn({ err }, "could not delete stale LTI logins"));
    },
    10 * 60 * 1000,
  );
  cleanup.unref();
  return {
    async stop() {
      clearInterval(cleanup);
      workers.delete(db);
      await worker.stop();
    },
  };
}
