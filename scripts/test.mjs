#!/usr/bin/env node
// `npm test`: everything, in order: build, lint, format, typecheck, unit and integration tests (Vitest, real
// Postgres) and end-to-end tests (Playwright in Debian's Chromium). Without DATABASE_URL it starts the machine's
// Postgres (installing it when missing) and uses a throwaway database for this run only; it installs Chromium
// when missing. It always runs every stage it can, exits non-zero on any failure, and ends with one line
// `N passed, N failed`.
//   npm test -- --only unit,integration     run only some stages (build, lint, format, typecheck, unit, integration, e2e)
import { mkdirSync, readFileSync, rmSync } from "node:fs";
import { createServer } from "node:net";
import { join } from "node:path";
import { build } from "./build.mjs";
import { ensureChromium } from "./lib/chromium.mjs";
import { createThrowawayDatabase, ensureLocalPostgres } from "./lib/postgres.mjs";
import { repoRoot } from "./lib/prisma-env.mjs";
import { run } from "./lib/run.mjs";
import { typecheck } from "./typecheck.mjs";

const onlyAt = process.argv.indexOf("--only");
const only = onlyAt > 0 ? new Set(process.argv[onlyAt + 1].split(",")) : null;
const wanted = (stage) => !only || only.has(stage);
const bin = (name) => join(repoRoot, "node_modules", ".bin", name);
const reportDir = join(repoRoot, ".cache", "test");
rmSync(reportDir, { recursive: true, force: true });
mkdirSync(reportDir, { recursive: true });

const stages = [];
const began = Date.now();
function record(name, passed, failed, ms, note = "", failures = []) {
  stages.push({ name, passed, failed, ms, note, failures });
  const mark = failed > 0 ? "FAIL" : "ok";
  console.log(
    `\n[test] ${mark} ${name}: ${passed} passed, ${failed} failed (${(ms / 1000).toFixed(1)} s)${note ? ` ${note}` : ""}\n`,
  );
}
async function stage(name, fn) {
  if (!wanted(name)) return;
  console.log(`\n[test] ── ${name} ──`);
  const started = Date.now();
  try {
    const { passed, failed, note, failures } = await fn();
    record(name, passed, failed, Date.now() - started, note, failures);
  } catch (err) {
    record(name, 0, 1, Date.now() - started, `(${err instanceof Error ? err.message : String(err)})`);
  }
}
function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}
const exitToCounts = (code) => (code === 0 ? { passed: 1, failed: 0 } : { passed: 0, failed: 1 });
// The first line of an error, without colour codes: enough to name what broke in the summary, which is the part
// of a long log that a CI page shows.
const firstLine = (text) =>
  String(text ?? "")
    .replace(new RegExp(`${String.fromCharCode(27)}\\[[0-9;]*m`, "g"), "")
    .split("\n")
    .find((line) => line.trim())
    ?.trim()
    .slice(0, 300) ?? "";
function vitestFailures(report) {
  const failures = [];
  for (const file of report.testResults ?? []) {
    const where = file.name.startsWith(repoRoot) ? file.name.slice(repoRoot.length + 1) : file.name;
    const failedTests = (file.assertionResults ?? []).filter((t) => t.status === "failed");
    for (const t of failedTests) failures.push(`${where} › ${t.fullName}: ${firstLine(t.failureMessages?.[0])}`);
    if (file.status === "failed" && failedTests.length === 0) failures.push(`${where}: ${firstLine(file.message)}`);
  }
  return failures;
}
function playwrightFailures(report) {
  const failures = [];
  const walk = (suite, titles) => {
    for (const spec of suite.specs ?? []) {
      for (const test of spec.tests ?? []) {
        if (test.status === "expected" || test.status === "skipped") continue;
        const error = test.results?.find((r) => r.error)?.error;
        failures.push(
          `${spec.file} › ${[...titles, spec.title].join(" › ")} (${test.status}): ${firstLine(error?.message)}`,
        );
      }
    }
    for (const child of suite.suites ?? []) walk(child, suite.file === child.file ? [...titles, child.title] : []);
  };
  for (const suite of report.suites ?? []) walk(suite, []);
  return failures;
}
function readJson(path) {
  try {
    return JSON.parse(readFileSync(path, "utf8"));
  } catch {
    return null;
  }
}

// ── environment ──
let database = null;
const env = { ...process.env, FORCE_COLOR: process.env.FORCE_COLOR ?? "1" };
const needsDb = ["integration", "e2e"].some(wanted);
const needsBrowser = wanted("e2e");
try {
  if (needsDb && !process.env.DATABASE_URL) {
    database = await createThrowawayDatabase(await ensureLocalPostgres());
    env.DATABASE_URL = database.url;
    console.log(`[test] using throwaway database ${database.name} on the machine's Postgres`);
  }
  if (needsBrowser) {
    env.CHROMIUM_PATH = await ensureChromium();
    // A free port, so that two test runs on one machine never collide.
    env.E2E_PORT ??= String(await freePort());
  }
} catch (err) {
  console.error(`[test] setup failed: ${err instanceof Error ? err.message : String(err)}`);
  console.log("\n0 passed, 1 failed");
  process.exit(1);
}

let built = false;
await stage("build", async () => {
  const code = await build();
  built = code === 0;
  return exitToCounts(code);
});
if (!wanted("build")) built = true;

await stage("lint", async () => exitToCounts(await run(bin("eslint"), ["."], { cwd: repoRoot, env })));
await stage("format", async () =>
  exitToCounts(await run(bin("prettier"), ["--check", "--log-level", "warn", "."], { cwd: repoRoot, env })),
);
await stage("typecheck", async () => {
  const results = await typecheck();
  return { passed: results.filter((r) => r.ok).length, failed: results.filter((r) => !r.ok).length };
});

async function vitest(project) {
  const out = join(reportDir, `vitest-${project}.json`);
  const code = await run(
    bin("vitest"),
    ["run", "--project", project, "--reporter=default", "--reporter=json", `--outputFile.json=${out}`],
    {
      cwd: repoRoot,
      env,
    },
  );
  const report = readJson(out);
  if (!report) return { passed: 0, failed: 1, note: `(vitest exited ${code} without a report)` };
  const failed = report.numFailedTests + (code !== 0 && report.numFailedTests === 0 ? 1 : 0);
  const note = report.numPendingTests ? `(${report.numPendingTests} skipped)` : "";
  const failures = vitestFailures(report);
  // Vitest fails a run on an error no test caught (an uncaught exception, an unhandled rejection) and writes it to
  // the log only: say so, since no test names it.
  if (code !== 0 && failures.length === 0)
    failures.push(`vitest exited ${code} with every test passed: an unhandled error, printed above "Test Files"`);
  return { passed: report.numPassedTests, failed, note, failures };
}
await stage("unit", () => vitest("unit"));
await stage("integration", () => vitest("integration"));

await stage("e2e", async () => {
  if (!built) return { passed: 0, failed: 1, note: "(not run: the build failed)" };
  const out = join(reportDir, "playwright.json");
  const code = await run(bin("playwright"), ["test", "-c", "e2e/playwright.config.ts"], {
    cwd: repoRoot,
    env: { ...env, PLAYWRIGHT_JSON_OUTPUT_NAME: out },
  });
  const report = readJson(out);
  if (!report?.stats) return { passed: 0, failed: 1, note: `(playwright exited ${code} without a report)` };
  const { expected, unexpected, flaky, skipped } = report.stats;
  const failed = unexpected + flaky + (code !== 0 && unexpected + flaky === 0 ? 1 : 0);
  return {
    passed: expected,
    failed,
    note: skipped ? `(${skipped} skipped)` : "",
    failures: playwrightFailures(report),
  };
});

await database?.drop().catch((err) => console.error(`[test] could not drop ${database.name}: ${err.message}`));

const passed = stages.reduce((n, s) => n + s.passed, 0);
const failed = stages.reduce((n, s) => n + s.failed, 0);
console.log("\n[test] summary");
for (const s of stages) {
  console.log(
    `  ${s.failed ? "FAIL" : "ok  "} ${s.name.padEnd(12)} ${String(s.passed).padStart(5)} passed ${String(s.failed).padStart(4)} failed ${(s.ms / 1000).toFixed(1).padStart(7)} s ${s.note}`,
  );
}
console.log(`  total time ${((Date.now() - began) / 1000).toFixed(0)} s`);
const failures = stages.flatMap((s) => (s.failures ?? []).map((f) => `  ${s.name}: ${f}`));
if (failures.length) console.log(`\n[test] what failed\n${failures.slice(0, 40).join("\n")}`);
console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
