#!/usr/bin/env node
// `npm run typecheck`: tsc --noEmit for each workspace's tsconfig and the root one, two at a time (the machines
// have two cores). Exits non-zero if any project has a type error. `--json FILE` records a result per project.
import { writeFileSync } from "node:fs";
import { repoRoot } from "./lib/prisma-env.mjs";
import { capture } from "./lib/run.mjs";

export const projects = [
  ".",
  "packages/quiz-schema",
  "packages/volume",
  "packages/renderer",
  "packages/test-lms",
  "apps/api",
  "apps/web",
  "datasets",
  "e2e",
];

export async function typecheck({ concurrency = 2 } = {}) {
  const tsc = `${repoRoot}node_modules/typescript/bin/tsc`;
  const results = [];
  const queue = [...projects];
  async function worker() {
    for (let project = queue.shift(); project !== undefined; project = queue.shift()) {
      const started = Date.now();
      const { code, stdout, stderr } = await capture(process.execPath, [tsc, "--noEmit", "-p", project], {
        cwd: repoRoot,
      });
      results.push({ project, ok: code === 0, ms: Date.now() - started, output: (stdout + stderr).trim() });
      const mark = code === 0 ? "ok  " : "FAIL";
      process.stdout.write(`[typecheck] ${mark} ${project} (${((Date.now() - started) / 1000).toFixed(1)} s)\n`);
      if (code !== 0) process.stdout.write(`${(stdout + stderr).trim()}\n`);
    }
  }
  await Promise.all(Array.from({ length: concurrency }, worker));
  return results;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const results = await typecheck();
  const jsonAt = process.argv.indexOf("--json");
  if (jsonAt > 0 && process.argv[jsonAt + 1]) writeFileSync(process.argv[jsonAt + 1], JSON.stringify(results));
  process.exit(results.every((r) => r.ok) ? 0 : 1);
}
