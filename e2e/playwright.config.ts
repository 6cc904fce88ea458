// Playwright drives Debian's Chromium against the built product, started once on a test port against the test
// run's throwaway Postgres (scripts/test.mjs passes DATABASE_URL).
import { defineConfig } from "@playwright/test";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "./chromium.ts";

const port = Number(process.env["E2E_PORT"] ?? 3100);
export const baseURL = `http://127.0.0.1:${port}`;

export default defineConfig({
  testDir: "./tests",
  outputDir: "../test-results/e2e",
  fullyParallel: false,
  workers: 1,
  retries: 0,
  timeout: 120_000,
  expect: { timeout: 20_000 },
  reporter: process.env["PLAYWRIGHT_JSON_OUTPUT_NAME"] ? [["list"], ["json"]] : [["list"]],
  use: {
    baseURL,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    launchOptions: { executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS },
    trace: "off",
    screenshot: "only-on-failure",
  },
  webServer: {
    command: "node --import tsx apps/api/src/main.ts",
    cwd: "..",
    url: `${baseURL}/readyz`,
    reuseExistingServer: false,
    timeout: 180_000,
    stdout: "ignore",
    stderr: "pipe",
    env: {
      PORT: String(port),
      HOST: "127.0.0.1",
      LOG_LEVEL: "warn",
      DEV_SIGNIN: "on",
      NODE_ENV: "test",
      // The test LMS registers by dynamic registration from loopback (lti/safe-fetch.ts refuses that otherwise).
      LTI_ALLOW_PRIVATE_URLS: "on",
      // One grading worker, as `npm start` runs: parameter answers are graded for real (tests/grading).
      GRADER_WORKERS: "1",
      ...(process.env["DATABASE_URL"] ? { DATABASE_URL: process.env["DATABASE_URL"] } : { DATA_DIR: ".data/e2e" }),
    },
  },
});
