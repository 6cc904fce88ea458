// The benches that need the whole product in a browser (`npm run bench -- ta-pass`): the e2e configuration with
// its own test folder, port and data folder, so a bench never shares a database with the tests or an earlier run.
import { defineConfig, type PlaywrightTestConfig } from "@playwright/test";
import base from "./playwright.config.ts";

const port = Number(process.env["BENCH_PORT"] ?? 3190);
// The e2e configuration has exactly one web server (playwright.config.ts).
const server = base.webServer as Extract<PlaywrightTestConfig["webServer"], { command: string }>;

export default defineConfig({
  ...base,
  testDir: "./bench",
  outputDir: "../test-results/bench",
  timeout: 1_800_000,
  use: { ...base.use, baseURL: `http://127.0.0.1:${port}` },
  webServer: {
    ...server,
    url: `http://127.0.0.1:${port}/readyz`,
    env: {
      ...server.env,
      PORT: String(port),
      ...(process.env["DATABASE_URL"] ? {} : { DATA_DIR: process.env["BENCH_DATA_DIR"] ?? ".data/bench" }),
    },
  },
});
