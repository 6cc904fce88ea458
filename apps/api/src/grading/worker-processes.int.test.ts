// Scale-out and crashes, with real processes: two grading workers (`npm run grader`'s entry point, each with its
// own Chromium) share one queue on one Postgres. One is killed with SIGKILL in the middle of a job; its jobs are
// taken again once their lease runs out, every answer is graded exactly once, and none is lost.
import { spawn, type ChildProcess } from "node:child_process";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { testCourse, type TestCourse } from "../testing/course.ts";
import { PARAMETER_TASKS, queueSettled, referenceAnswer, submitTasks, waitFor } from "../testing/grading.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";

const WORKER = fileURLToPath(new URL("./worker-main.ts", import.meta.url));
const ROOT = fileURLToPath(new URL("../../../../", import.meta.url));

interface WorkerProcess {
  child: ChildProcess;
  lines: Record<string, unknown>[];
  exited: Promise<number | null>;
}

function startWorker(databaseUrl: string): WorkerProcess {
  const child = spawn(process.execPath, ["--import", "tsx", WORKER], {
    cwd: ROOT,
    env: {
      ...process.env,
      DATABASE_URL: databaseUrl,
      NODE_ENV: "test",
      LOG_LEVEL: "info",
      GRADER_LEASE_SECONDS: "3",
      GRADER_BATCH: "4",
      GRADER_POLL_MS: "200",
      GRADER_RENDER_SIZE: "128",
    },
    stdio: ["ignore", "pipe", "pipe"],
  });
  const lines: Record<string, unknown>[] = [];
  let buffer = "";
  child.stdout.on("data", (d: Buffer) => {
    buffer += d.toString();
    for (let nl = buffer.indexOf("\n"); nl >= 0; nl = buffer.indexOf("\n")) {
      const line = buffer.slice(0, nl);
      buffer = buffer.slice(nl + 1);
      try {
        lines.push(JSON.parse(line) as Record<string, unknown>);
      } catch {
        // not a log line
      }
    }
  });
  const exited = new Promise<number | null>((resolve) => child.on("exit", (code) => resolve(code)));
  return { child, lines, exited };
}

let server: TestServer;
let course: TestCourse;
const workers: WorkerProcess[] = [];

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "worker-processes");
  await server.ctx.db().gradingJob.deleteMany({}); // this file owns the queue while it runs
});
afterAll(async () => {
  for (const w of workers) w.child.kill("SIGKILL");
  await server?.close();
});

describe("two worker processes on one queue", () => {
  it("grade every answer exactly once, even when one is killed mid-job", async () => {
    const db = server.ctx.db();
    const attempts: string[] = [];
    for (const name of ["Ana", "Ben", "Cy", "Di"])
      attempts.push((await submitTasks(server, course, `${name} Parallel`, referenceAnswer)).attemptId);
    const jobs = await db.gradingJob.findMany({ where: { attemptId: { in: attempts } }, select: { id: true } });
    expect(jobs).toHaveLength(attempts.length * PARAMETER_TASKS.length);

    const a = startWorker(inject("databaseUrl"));
    const b = startWorker(inject("databaseUrl"));
    workers.push(a, b);
    const pidOf = (w: WorkerProcess) => `:${w.child.pid}:`;
    // Kill A while it holds jobs and has graded at least one, so some of its batch is in hand.
    const held = await waitFor(
      "worker A to be in the middle of a batch",
      async () => {
        const doneByA = a.lines.filter((l) => l["msg"] === "grading job").length;
        if (doneByA === 0) return null;
        const holding = await db.gradingJob.findMany({
          where: { status: "running", lockedBy: { contains: pidOf(a) } },
          select: { id: true },
        });
        return holding.length > 0 ? holding.map((h) => h.id) : null;
      },
      120_000,
    );
    a.child.kill("SIGKILL");
    await a.exited;
    const gradedByABeforeDeath = new Set(
      a.lines.filter((l) => l["msg"] === "grading job" && l["outcome"] !== "lost").map((l) => l["job"] as string),
    );

    await queueSettled(server, attempts, 180_000);
    const all = await db.gradingJob.findMany({ where: { attemptId: { in: attempts } } });
    expect(all.filter((j) => j.status !== "done").map((j) => [j.questionId, j.status, j.reason])).toEqual([]);
    // A's jobs in hand were taken again by B, on their second try.
    for (const id of held) {
      const job = all.find((j) => j.id === id)!;
      expect(job.tries, id).toBe(2);
      expect(gradedByABeforeDeath.has(id)).toBe(false);
    }
    // Each answer got exactly one grader score: no job ended twice and none is missing.
    const changes = await db.scoreChange.groupBy({
      by: ["attemptId", "questionId"],
      where: { attemptId: { in: attempts }, source: "grader" },
      _count: true,
    });
    expect(changes).toHaveLength(all.length);
    expect(changes.every((c) => c._count === 1)).toBe(true);
    const graded = [...a.lines, ...b.lines].filter(
      (l) => l["msg"] === "grading job" && (l["outcome"] === "graded" || l["outcome"] === "needs_review"),
    );
    expect(graded.map((l) => l["job"]).sort()).toEqual(all.map((j) => j.id).sort());
    // Both did work: the queue was shared.
    expect(b.lines.some((l) => l["msg"] === "grading job")).toBe(true);
    // Every job logged its timings.
    for (const l of graded) expect(Object.keys(l["ms"] as object)).toEqual(expect.arrayContaining(["render", "total"]));

    // The survivor stops cleanly on SIGTERM and says so in its worker row.
    b.child.kill("SIGTERM");
    expect(await b.exited).toBe(0);
    const rows = await db.gradingWorker.findMany({
      where: { pid: { in: [a.child.pid!, b.child.pid!] } },
      orderBy: { startedAt: "asc" },
    });
    expect(rows.find((r) => r.pid === b.child.pid)?.stoppedAt).not.toBeNull();
    expect(rows.find((r) => r.pid === a.child.pid)?.stoppedAt).toBeNull();
  });
});
