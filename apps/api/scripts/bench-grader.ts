// `npm run bench -- grader`: a class of 200 students submits the paper quiz's seven parameter tasks (answers
// drawn, seeded, from the reference, a careful student's slips, single mistakes, doing nothing and random
// settings), and the real queue grades them with 1 and then 2 worker processes (`npm run grader`'s entry point,
// each with its own Chromium) on a real Postgres: answers per second, p50 and p95 per answer, the class's time.
// The peer, measured in the same run: the headless renderer alone drawing the same answers one after another (no
// queue, no database, no scoring), i.e. what grading costs beyond the render every answer needs.
// Knobs: BENCH_STUDENTS (200), BENCH_PEER_ANSWERS (280), GRADER_RENDER_SIZE (256).
// Run it alone: `flock /tmp/vv-heavy.lock npm run bench -- grader`.
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import type { AttemptView, ParameterTask, RenderParams } from "@volumevisual/quiz-schema";
import pg from "pg";
import { repoRoot } from "../../../scripts/lib/prisma-env.mjs";
import { loadConfig } from "../src/config.ts";
import { createGradingRenderer } from "../src/grading/render-pool-renderer.ts";
import { parseQuizYaml } from "../src/quiz/load-yaml.ts";
import { startChildServer } from "../src/testing/child-server.ts";
import { benchDatabase } from "./bench-database.ts";
import { breakCriterion, perturbations, randomAnswer, seeded } from "../src/grading/synthetic-answers.ts";

const STUDENTS = Number(process.env["BENCH_STUDENTS"] ?? 200);
const PEER_ANSWERS = Number(process.env["BENCH_PEER_ANSWERS"] ?? 280);
const SIZE = loadConfig({ ...process.env, NODE_ENV: "test" }).GRADER_RENDER_SIZE;
const WORKER = fileURLToPath(new URL("../src/grading/worker-main.ts", import.meta.url));
const log = (s: string) => process.stdout.write(`[bench grader] ${s}\n`);

const quiz = parseQuizYaml(
  readFileSync(`${repoRoot}quizzes/volumevisual-paper.yaml`, "utf8"),
  "volumevisual-paper.yaml",
);
const tasks = quiz.questions.filter((q): q is ParameterTask => q.kind === "parameter-task");

/** What one student answers to each task, seeded: most answers are near the reference, as in a real class. */
function answersOf(student: number): Map<string, RenderParams> {
  const random = seeded(9000 + student);
  const out = new Map<string, RenderParams>();
  for (const t of tasks) {
    const slips = perturbations(t);
    const breaks = t.rubric.criteria
      .filter((c) => c.kind !== "manual")
      .map((c) => breakCriterion(t, c))
      .filter((b) => !b.unlocked);
    const roll = random();
    const pick = <T>(xs: T[]) => xs[Math.floor(random() * xs.length)]!;
    const params =
      roll < 0.25
        ? t.reference
        : roll < 0.55 && slips.length > 0
          ? pick(slips).params
          : roll < 0.8 && breaks.length > 0
            ? pick(breaks).params
            : roll < 0.9
              ? t.scene.initial
              : randomAnswer(t, random).params;
    out.set(t.id, params);
  }
  return out;
}

const percentile = (sorted: number[], p: number) =>
  sorted.length === 0 ? NaN : sorted[Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1)]!;

const database = await benchDatabase("vv_bench_grader");
const url = database.url;
const server = await startChildServer({ DATABASE_URL: url, GRADER_WORKERS: "0" });
const client = new pg.Client({ connectionString: url });
await client.connect();

async function submitClass(): Promise<void> {
  const started = Date.now();
  for (let i = 0; i < STUDENTS; i += 20) {
    await Promise.all(
      Array.from({ length: Math.min(20, STUDENTS - i) }, async (_, k) => {
        const n = i + k;
        const res = await fetch(`${server.url}/api/dev/sign-in`, {
          method: "POST",
          headers: { "content-type": "application/json" },
          body: JSON.stringify({ name: `Bench student ${n}`, role: "student" }),
        });
        const headers = { cookie: (res.headers.get("set-cookie") ?? "").split(";")[0] ?? "" };
        const { placements } = (await (await fetch(`${server.url}/api/placements`, { headers })).json()) as {
          placements: { id: string }[];
        };
        const view = (await (
          await fetch(`${server.url}/api/placements/${placements[0]!.id}/attempts`, { method: "POST", headers })
        ).json()) as AttemptView;
        for (const [questionId, params] of answersOf(n)) {
          const saved = await fetch(`${server.url}/api/attempts/${view.attempt.id}/answers/${questionId}`, {
            method: "PUT",
            headers: { ...headers, "content-type": "application/json" },
            body: JSON.stringify({ version: 1, value: { kind: "parameter-task", params } }),
          });
          if (saved.status !== 200) throw new Error(`save ${questionId}: ${saved.status} ${await saved.text()}`);
        }
        await fetch(`${server.url}/api/attempts/${view.attempt.id}/submit`, { method: "POST", headers });
      }),
    );
  }
  log(
    `${STUDENTS} students submitted ${STUDENTS * tasks.length} parameter answers (${((Date.now() - started) / 1000).toFixed(1)} s)`,
  );
}

interface Phase {
  workers: number;
  seconds: number;
  answers: number;
  perAnswer: { p50: number; p95: number; render50: number; store50: number };
  failed: number;
}

async function gradeWith(workers: number): Promise<Phase> {
  await client.query(
    `UPDATE "GradingJob" SET status = 'queued', tries = 0, "lockedBy" = NULL, "leaseUntil" = NULL,
       "finishedAt" = NULL, "runAfter" = now(), timings = NULL`,
  );
  const { rows: count } = await client.query<{ n: number }>(`SELECT count(*)::int AS n FROM "GradingJob"`);
  const started = Date.now();
  // Each job's log line has its times, the final write of its result included (`ms.all`).
  const perAnswer: number[] = [];
  const stores: number[] = [];
  const children = Array.from({ length: workers }, () => {
    const child = spawn(process.execPath, ["--import", "tsx", WORKER], {
      cwd: repoRoot,
      env: { ...process.env, DATABASE_URL: url, LOG_LEVEL: "info", GRADER_RENDER_SIZE: String(SIZE) },
      stdio: ["ignore", "pipe", "inherit"],
    });
    let buffer = "";
    child.stdout.on("data", (d: Buffer) => {
      buffer += d.toString();
      for (let nl = buffer.indexOf("\n"); nl >= 0; nl = buffer.indexOf("\n")) {
        const line = buffer.slice(0, nl);
        buffer = buffer.slice(nl + 1);
        if (!line.includes('"grading job"')) continue;
        const ms = (JSON.parse(line) as { ms?: { all?: number; store?: number } }).ms;
        if (typeof ms?.all === "number") perAnswer.push(ms.all);
        if (typeof ms?.store === "number") stores.push(ms.store);
      }
    });
    return child;
  });
  for (;;) {
    await new Promise((r) => setTimeout(r, 500));
    const { rows } = await client.query<{ n: number }>(
      `SELECT count(*)::int AS n FROM "GradingJob" WHERE status IN ('queued', 'running')`,
    );
    if (rows[0]!.n === 0) break;
  }
  const seconds = (Date.now() - started) / 1000;
  await Promise.all(children.map((c) => new Promise((done) => (c.once("exit", done), c.kill("SIGTERM")))));
  const { rows } = await client.query<{ render: number; status: string }>(
    `SELECT (timings->>'render')::float AS render, status::text AS status FROM "GradingJob"`,
  );
  const totals = perAnswer.sort((a, b) => a - b);
  const renders = rows.map((r) => r.render).sort((a, b) => a - b);
  return {
    workers,
    seconds,
    answers: count[0]!.n,
    perAnswer: {
      p50: percentile(totals, 50),
      p95: percentile(totals, 95),
      render50: percentile(renders, 50),
      store50: percentile(
        stores.sort((a, b) => a - b),
        50,
      ),
    },
    failed: rows.filter((r) => r.status === "failed").length,
  };
}

/** The peer: the same answers rendered one after another by one headless renderer, grouped by data set. */
async function bareRenders(): Promise<{ answers: number; seconds: number }> {
  const renderer = createGradingRenderer({ size: SIZE, timeoutMs: 120_000 });
  const answers: RenderParams[] = [];
  for (const t of tasks)
    for (let s = 0; s < Math.ceil(PEER_ANSWERS / tasks.length); s++) answers.push(answersOf(s).get(t.id)!);
  const started = Date.now();
  for (const params of answers) await renderer.render(params, "dvr", SIZE);
  const seconds = (Date.now() - started) / 1000;
  await renderer.close();
  return { answers: answers.length, seconds };
}

try {
  await submitClass();
  const one = await gradeWith(1);
  const two = await gradeWith(2);
  const peer = await bareRenders();
  const peerPerAnswer = (peer.seconds * 1000) / peer.answers;
  log(`render size ${SIZE}x${SIZE}; times include starting each worker's Chromium and loading every data set`);
  const rows = [
    "| Workers | Answers | Class graded in | Answers/s | Per answer p50 | p95 | Render p50 | Writing the result p50 | Failed |",
    "|---|---|---|---|---|---|---|---|---|",
    ...[one, two].map(
      (p) =>
        `| ${p.workers} | ${p.answers} | ${p.seconds.toFixed(1)} s | ${(p.answers / p.seconds).toFixed(2)} | ${p.perAnswer.p50.toFixed(0)} ms | ${p.perAnswer.p95.toFixed(0)} ms | ${p.perAnswer.render50.toFixed(0)} ms | ${p.perAnswer.store50.toFixed(0)} ms | ${p.failed} |`,
    ),
  ];
  for (const r of rows) log(r);
  log(
    `peer (the headless renderer alone, ${peer.answers} of the same answers): ${peerPerAnswer.toFixed(0)} ms per answer, ${(peer.answers / peer.seconds).toFixed(2)} answers/s`,
  );
  log(
    `ratio: 1 worker grades at ${((one.answers / one.seconds / (peer.answers / peer.seconds)) * 100).toFixed(0)}% of the bare renderer's rate; 2 workers at ${((two.answers / two.seconds / (peer.answers / peer.seconds)) * 100).toFixed(0)}%`,
  );
  log(
    `targets: at most 0.5 s per answer per worker (1 worker: ${(one.seconds / one.answers).toFixed(3)} s; 2 workers: ${((2 * two.seconds) / two.answers).toFixed(3)} s); the class in at most 6 minutes with 2 workers (${(two.seconds / 60).toFixed(1)} min)`,
  );
} finally {
  await client.end();
  server.process.kill("SIGTERM");
  await server.exited;
  await database.drop();
}
