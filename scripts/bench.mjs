#!/usr/bin/env node
// `npm run bench`: every workspace's own `bench` script, in dependency order, each printing its numbers beside a
// named peer (vtk.js, three.js) measured in the same run, with the ratios. Benchmarks never gate CI on time.
//   npm run bench -- volume        only the workspaces (or `bench:<name>` scripts) whose name contains "volume"
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { repoRoot } from "./lib/prisma-env.mjs";
import { run } from "./lib/run.mjs";

const root = JSON.parse(readFileSync(join(repoRoot, "package.json"), "utf8"));
const filter = process.argv.slice(2);
let failed = 0;
for (const ws of root.workspaces) {
  const manifest = JSON.parse(readFileSync(join(repoRoot, ws, "package.json"), "utf8"));
  // Match the name without its scope: every workspace is "@volumevisual/...". A workspace's `bench:<name>` scripts
  // are benches of their own, picked by that name (`npm run bench -- grader`).
  const short = manifest.name.split("/").pop();
  const scripts = Object.keys(manifest.scripts ?? {}).filter((s) => s === "bench" || s.startsWith("bench:"));
  for (const script of scripts) {
    const name = script === "bench" ? short : script.slice("bench:".length);
    if (filter.length && !filter.some((f) => short.includes(f) || name.includes(f))) continue;
    console.log(`\n=== ${manifest.name}${script === "bench" ? "" : ` ${name}`} ===\n`);
    const code = await run("npm", ["run", "-s", script, "-w", manifest.name], { cwd: repoRoot });
    if (code !== 0) failed++;
  }
}
process.exit(failed ? 1 : 0);
