// Starts a real API process-in-a-test on a free port against a real database, with logs captured in memory so a
// test can assert on them.
import { Writable } from "node:stream";
import { loadConfig } from "../config.ts";
import { createLogger } from "../logger.ts";
import { startServer, type RunningServer } from "../server.ts";

export interface TestServer extends RunningServer {
  logs: Record<string, unknown>[];
  fetch(path: string, init?: RequestInit): Promise<Response>;
}

export async function startTestServer(env: Record<string, string | undefined>): Promise<TestServer> {
  const config = loadConfig({
    NODE_ENV: "test",
    PORT: "0",
    HOST: "127.0.0.1",
    LOG_LEVEL: "info",
    // The test LMS (packages/test-lms) serves its registration endpoints on loopback.
    LTI_ALLOW_PRIVATE_URLS: "on",
    ...env,
  });
  const logs: Record<string, unknown>[] = [];
  const sink = new Writable({
    write(chunk: Buffer, _enc, done) {
      for (const line of chunk.toString().split("\n")) if (line) logs.push(JSON.parse(line) as Record<string, unknown>);
      done();
    },
  });
  const running = await startServer(config, createLogger(config.LOG_LEVEL, sink));
  return {
    ...running,
    logs,
    fetch: (path, init) => fetch(new URL(path, running.url), init),
  };
}
