// `npm start` ends here: read the configuration, start the server, print where it listens, stop cleanly on
// SIGINT/SIGTERM. Any configuration problem ends the process with one line saying what to fix.
import { ConfigError, devSwitchesOn, exitWithMessage, loadConfigOrExit } from "./config.ts";
import { createLogger } from "./logger.ts";
import { startServer } from "./server.ts";

// Everything this process and its children (grading workers, data set builds) write is theirs alone: the embedded
// database, the tool's keys in it and the caches in DATA_DIR (db/data-dir.ts fixes what older versions wrote).
process.umask(0o077);
const config = loadConfigOrExit();
const log = createLogger(config.LOG_LEVEL);

try {
  const running = await startServer(config, log);
  log.info({ url: running.url, embeddedDatabase: !config.DATABASE_URL }, "ready");
  const switches = devSwitchesOn(config);
  if (switches.length > 0) {
    log.warn({ switches, host: config.HOST }, "development switches are on");
    process.stdout.write(
      `\nWarning: for development only: ${switches.join("; ")}. Listening on ${config.HOST}; set NODE_ENV=production for a server others use.\n`,
    );
  }
  process.stdout.write(`\nVolumeVisual is ready at ${running.url}\n\n`);
  let stopping = false;
  const stop = (signal: string) => {
    if (stopping) return;
    stopping = true;
    log.info({ signal }, "shutting down");
    running.close().then(
      () => process.exit(0),
      (err: unknown) => {
        log.error({ err }, "error while shutting down");
        process.exit(1);
      },
    );
  };
  process.on("SIGINT", () => stop("SIGINT"));
  process.on("SIGTERM", () => stop("SIGTERM"));
} catch (err) {
  if (err instanceof ConfigError) exitWithMessage(err.message);
  log.fatal({ err }, "could not start");
  exitWithMessage(`VolumeVisual could not start: ${err instanceof Error ? err.message : String(err)}`);
}
