// `npm run demo-class`: fills the development sign-in's demo course with the SYNTHETIC demo class (demo-class.ts)
// and grades its parameter answers with the real grader (the grading worker of `npm run grader`, in this process,
// with its own headless Chromium). Works on DATABASE_URL, or on the embedded database in DATA_DIR when the server is
// not running (the two cannot share it), as `npm run lti` does.
import { randomBytes } from "node:crypto";
import { resolve } from "node:path";
import { parseArgs } from "node:util";
import { ConfigError, loadConfig, type Config } from "../config.ts";
import type { Db } from "../db/client.ts";
import { withCommandDatabase } from "../db/command-database.ts";
import { createGradingRenderer } from "../grading/render-pool-renderer.ts";
import { startGradingWorker } from "../grading/worker.ts";
import { createLogger } from "../logger.ts";
import { finishDemoReviews, resetDemoClass, seedDemoClass } from "./demo-class.ts";

const USAGE = `usage: npm run demo-class [-- --reset] [-- --no-grade]

Fills the demo course of the development sign-in with 19 SYNTHETIC students ("Sample student 01" to "19"; 11 who
took a visualization course, 8 who did not, as the paper's study), each with a submitted attempt of the paper quiz
and an answer to its survey. Running it again adds nothing.

  --reset      remove the synthetic students (and everything of theirs) first, then make the class again
  --no-grade   leave the parameter answers to the grader of \`npm start\`; run this again afterwards to score the
               criteria a person scores`;

const log = (line: string) => process.stdout.write(`${line}\n`);

/** Runs one grading worker here until no job of these attempts is queued or running. */
async function gradeHere(db: Db, config: Config, attemptIds: string[]): Promise<void> {
  const waiting = () =>
    db.gradingJob.count({ where: { attemptId: { in: attemptIds }, status: { in: ["queued", "running"] } } });
  const total = await waiting();
  if (total === 0) return;
  log(`Grading ${total} parameter answers with the real grader (headless Chromium); this takes a few minutes...`);
  const renderer = createGradingRenderer({
    size: config.GRADER_RENDER_SIZE,
    timeoutMs: config.GRADER_RENDER_TIMEOUT_SECONDS * 1000,
    datasetsRoot: config.DATASETS_ROOT,
  });
  const worker = startGradingWorker({
    db,
    log: createLogger(config.LOG_LEVEL === "info" ? "warn" : config.LOG_LEVEL),
    renderer,
    workerId: `demo-class:${process.pid}:${randomBytes(3).toString("hex")}`,
    size: config.GRADER_RENDER_SIZE,
    leaseMs: config.GRADER_LEASE_SECONDS * 1000,
    batch: config.GRADER_BATCH,
    pollMs: 500,
    retry: { baseMs: config.GRADER_RETRY_MS, maxMs: 60_000 },
  });
  try {
    let reported = Date.now();
    for (let left = total; left > 0; left = await waiting()) {
      if (Date.now() - reported > 15_000) {
        log(`  ${total - left} of ${total} graded`);
        reported = Date.now();
      }
      await new Promise((r) => setTimeout(r, 500));
    }
  } finally {
    await worker.stop();
    await renderer.close().catch(() => undefined);
  }
  const t = worker.tally;
  log(`Graded: ${t.done} answers${t.failed ? `, ${t.failed} could not be graded (see the settings page)` : ""}.`);
}

async function run(db: Db, config: Config, values: { reset?: boolean; "no-grade"?: boolean }): Promise<number> {
  if (values.reset) {
    const removed = await resetDemoClass(db);
    log(removed ? `Removed ${removed} synthetic students of the demo class.` : "There was no demo class to remove.");
  }
  const s = await seedDemoClass(db);
  if (s.submitted === 0)
    log(
      `The demo class exists already (${s.students} synthetic students); nothing new was added. --reset makes it again.`,
    );
  else
    log(
      `Made the demo class: ${s.submitted} SYNTHETIC students submitted the paper quiz; ${s.surveyResponses} answered ` +
        `the survey; ${s.tagged} tagged "VolVis-familiar"; ${s.scoredByStaff} answers scored by "Sample TA".`,
    );
  if (!values["no-grade"]) {
    await gradeHere(db, config, s.attemptIds);
    const reviewed = await finishDemoReviews(db);
    if (reviewed) log(`"Sample TA" reviewed ${reviewed} parameter answers (their criteria a person scores).`);
  } else if (s.waitingForGrader > 0)
    log(
      `${s.waitingForGrader} parameter answers wait for the grader: \`npm start\` grades them; run this command again ` +
        "afterwards so that the criteria a person scores are scored.",
    );
  const base = (config.PUBLIC_URL ?? `http://localhost:${config.PORT}`).replace(/\/+$/, "");
  log(
    `\nThese students are synthetic (made by \`npm run demo-class\`), not real people.\n` +
      `Sign in at ${base}/sign-in as an instructor of the demo course and open\n` +
      `${base}/placements/${s.placementId}/statistics`,
  );
  return 0;
}

async function main(): Promise<number> {
  let values: { reset?: boolean; "no-grade"?: boolean; help?: boolean };
  let config: Config;
  try {
    ({ values } = parseArgs({
      args: process.argv.slice(2),
      options: { reset: { type: "boolean" }, "no-grade": { type: "boolean" }, help: { type: "boolean" } },
      strict: true,
    }));
    config = loadConfig();
  } catch (err) {
    console.error(`${err instanceof Error ? err.message : String(err)}\n\n${USAGE}`);
    return err instanceof ConfigError ? 1 : 2;
  }
  if (values.help) {
    log(USAGE);
    return 0;
  }
  try {
    return await withCommandDatabase(config, 4, (db) => run(db, config, values));
  } catch (err) {
    console.error(`The demo class could not be made: ${err instanceof Error ? err.message : String(err)}`);
    return 1;
  }
}

if (process.argv[1] && import.meta.url === new URL(`file://${resolve(process.argv[1])}`).href)
  process.exitCode = await main();
