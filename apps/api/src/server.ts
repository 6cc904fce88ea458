// Starting and stopping one API process. Order matters: the port is bound first (a busy port fails at once and
// /healthz answers during start-up), then the database is started or reached, migrated and attached.
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { isAbsolute, resolve } from "node:path";
import { createApp } from "./app.ts";
import { assertServable, ConfigError, keyBytes, type Config } from "./config.ts";
import { createContext, type AppContext } from "./context.ts";
import { closeDb, createDb, dbOptionsOf, type Db } from "./db/client.ts";
import { assertReachable } from "./db/connect.ts";
import { secureDataDir } from "./db/data-dir.ts";
import { startEmbeddedPostgres, type EmbeddedDatabase } from "./db/embedded.ts";
import { applyMigrations, pendingMigrationsAt, repoRoot } from "./db/migrations.ts";
import { startGraderProcesses } from "./grading/supervisor.ts";
import type { Logger } from "./logger.ts";
import { startLti } from "./lti/start.ts";
import { startDeadlineSweeper } from "./quiz/sweeper.ts";
import { inBackground, prepareInstalledQuizImages } from "./quiz/images/quiz-image-service.ts";
import { defaultQuizDir, syncQuizzes } from "./quiz/sync.ts";
import { loadInstalledSurveys } from "./survey/load-surveys.ts";

export interface RunningServer {
  url: string;
  port: number;
  ctx: AppContext;
  databaseUrl: string;
  close(): Promise<void>;
}

export async function startServer(config: Config, log: Logger): Promise<RunningServer> {
  assertServable(config);
  const ctx = createContext(config, log);
  const server = createServer(createApp(ctx));
  await listen(server, config.PORT, config.HOST);
  const { port } = server.address() as AddressInfo;

  let embedded: EmbeddedDatabase | null = null;
  let db: Db | null = null;
  try {
    let databaseUrl = config.DATABASE_URL;
    const dataDir = isAbsolute(config.DATA_DIR) ? config.DATA_DIR : resolve(repoRoot, config.DATA_DIR);
    const { fixed } = secureDataDir(dataDir);
    if (fixed > 0) log.info({ dataDir, fixed }, "took group and other permissions off files in DATA_DIR");
    if (!databaseUrl) {
      log.info({ dataDir }, "starting the embedded Postgres (PGlite)");
      embedded = await startEmbeddedPostgres(dataDir);
      databaseUrl = embedded.url;
    }
    await assertReachable(databaseUrl, config.DB_CONNECT_TIMEOUT_MS);
    const pending = await pendingMigrationsAt(databaseUrl);
    if (pending.length > 0) {
      log.info({ pending }, "applying database migrations");
      await applyMigrations(databaseUrl);
    }
    db = createDb(databaseUrl, dbOptionsOf(config, log));
    await syncQuizzes(db, defaultQuizDir, log);
    loadInstalledSurveys(log);
    ctx.attachDb(db);
    // Every image a quiz can show, rendered before a student asks (quiz/images/quiz-image-service.ts); no request
    // waits for it, and the server answers meanwhile.
    inBackground(ctx, "rendering the installed quizzes' images ahead", () => prepareInstalledQuizImages(ctx));
    const sweeper = startDeadlineSweeper(db, log);
    const lti = await startLti(db, log, {
      retryBaseMs: config.LTI_RETRY_MS,
      keyEncryptionKey: config.LTI_KEY_ENCRYPTION_KEY ? keyBytes(config.LTI_KEY_ENCRYPTION_KEY) : null,
    });
    ctx.onClose(() => lti.stop());
    if (config.graderWorkers > 0) {
      const graders = startGraderProcesses({ count: config.graderWorkers, databaseUrl, log });
      ctx.onClose(() => graders.stop());
    }

    const url = `http://localhost:${port}/`;
    return {
      url,
      port,
      ctx,
      databaseUrl,
      async close() {
        await new Promise<void>((done) => server.close(() => done()));
        server.closeAllConnections();
        await ctx.runCloseHooks();
        await sweeper.stop();
        if (db) await closeDb(db);
        await embedded?.stop();
      },
    };
  } catch (err) {
    server.close();
    await ctx.runCloseHooks();
    if (db) await closeDb(db).catch(() => undefined);
    await embedded?.stop().catch(() => undefined);
    throw err;
  }
}

function listen(server: Server, port: number, host: string): Promise<void> {
  return new Promise((resolveListen, reject) => {
    const onError = (err: NodeJS.ErrnoException) => {
      if (err.code === "EADDRINUSE")
        reject(new ConfigError(`PORT ${port} is already in use; stop the other process or set PORT to a free port.`));
      else if (err.code === "EACCES")
        reject(new ConfigError(`PORT ${port} needs privileges this process lacks; set PORT to 1024 or above.`));
      else if (err.code === "EADDRNOTAVAIL" || err.code === "ENOTFOUND")
        reject(new ConfigError(`HOST ${host} is not an address of this machine; set HOST to 0.0.0.0 or 127.0.0.1.`));
      else reject(err);
    };
    server.once("error", onError);
    server.listen(port, host, () => {
      server.off("error", onError);
      resolveListen();
    });
  });
}
