// `npm start` runs GRADER_WORKERS grading worker processes beside the API (worker-main.ts), on the same database
// (the embedded one is reached over its loopback port like any Postgres). A worker that exits unexpectedly is
// started again after a backoff; closing the API stops them (SIGTERM, then SIGKILL after a grace period).
import { spawn, type ChildProcess } from "node:child_process";
import { fileURLToPath } from "node:url";
import { repoRoot } from "../db/migrations.ts";
import type { Logger } from "../logger.ts";

const WORKER_MAIN = fileURLToPath(new URL("./worker-main.ts", import.meta.url));

export interface GraderProcesses {
  readonly pids: number[];
  stop(): Promise<void>;
}

export function startGraderProcesses(options: {
  count: number;
  databaseUrl: string;
  log: Logger;
  env?: NodeJS.ProcessEnv;
  graceMs?: number;
}): GraderProcesses {
  const children = new Set<ChildProcess>();
  let stopped = false;
  const graceMs = options.graceMs ?? 15_000;

  function launch(slot: number, restarts: number) {
    const child = spawn(process.execPath, ["--import", "tsx", WORKER_MAIN], {
      cwd: repoRoot,
      env: {
        ...process.env,
        ...options.env,
        DATABASE_URL: options.databaseUrl,
        VV_GRADER_PARENT_PID: String(process.pid),
      },
      stdio: ["ignore", "inherit", "inherit"],
    });
    children.add(child);
    const started = Date.now();
    child.on("exit", (code, signal) => {
      children.delete(child);
      if (stopped) return;
      // A worker that ran a while before dying starts over from the first delay.
      const again = Date.now() - started > 60_000 ? 0 : restarts + 1;
      const delay = Math.min(30_000, 1000 * 2 ** again);
      options.log.warn({ slot, code, signal, restartInMs: delay }, "a grading worker exited; starting it again");
      setTimeout(() => !stopped && launch(slot, again), delay).unref();
    });
  }
  for (let slot = 0; slot < options.count; slot++) launch(slot, 0);
  options.log.info({ workers: options.count }, "grading workers started");

  return {
    get pids() {
      return [...children].flatMap((c) => (c.pid ? [c.pid] : []));
    },
    async stop() {
      stopped = true;
      await Promise.all(
        [...children].map(
          (child) =>
            new Promise<void>((done) => {
              if (child.exitCode !== null || child.signalCode !== null) return done();
              const kill = setTimeout(() => child.kill("SIGKILL"), graceMs);
              child.once("exit", () => {
                clearTimeout(kill);
                done();
              });
              child.kill("SIGTERM");
            }),
        ),
      );
    },
  };
}
