// `npm run bench -- statistics`: the statistics of a class of 500 students on the paper quiz's 21 questions, through
// the whole route (GET /api/placements/:id/statistics: the database load, every figure, the JSON), against the
// budget of 2 s, on a real Postgres and the API as a child process. The class is made the way a real one is:
// attempts submitted through submitAttempt (choice scoring at submit), text answers scored by a person and
// parameter answers by the grader, each through writeScore and refreshTotal, so the scores carry criteria, sources
// and history as real ones do. Printed beside the route: the same figures computed in this process, split into
// the load and the computing, and the split by staff tags (every figure twice more).
// Knobs: BENCH_STUDENTS (500), BENCH_RUNS (7). Run it alone: `flock /tmp/vv-heavy.lock npm run bench -- statistics`.
import { randomBytes } from "node:crypto";
import { mulberry32, type Question } from "@volumevisual/quiz-schema";
import { loadStatisticsRows } from "../src/analytics/load-statistics-rows.ts";
import { groupStatistics } from "../src/analytics/placement-statistics.ts";
import { createSession } from "../src/auth/session.ts";
import { createDb } from "../src/db/client.ts";
import { lockAttempt, refreshTotal, writeScore } from "../src/quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../src/quiz/quiz-store.ts";
import { submitAttempt } from "../src/quiz/submit.ts";
import { startChildServer } from "../src/testing/child-server.ts";
import { benchDatabase } from "./bench-database.ts";

const STUDENTS = Number(process.env["BENCH_STUDENTS"] ?? 500);
const RUNS = Number(process.env["BENCH_RUNS"] ?? 7);
const BUDGET_MS = 2000;
const QUIZ = "volumevisual-paper";
const log = (s: string) => process.stdout.write(`[bench statistics] ${s}\n`);

const database = await benchDatabase("vv_bench_stats");
const url = database.url;
// The child syncs the shipped quizzes at start; no grader runs, so the scores below are the only ones.
const server = await startChildServer({ DATABASE_URL: url, GRADER_WORKERS: "0" });
const db = createDb(url, { poolSize: 6 });

const random = mulberry32(20261217);
const pick = <T>(xs: readonly T[]) => xs[Math.floor(random() * xs.length)]!;
/** Multiples of 5 up to `max`, weighted towards the top as a class that studied would score. */
const someOf = (max: number) => Math.min(max, Math.round((max * Math.sqrt(random())) / 5) * 5);

async function makeClass(): Promise<{ placementId: string; cookie: string }> {
  const run = randomBytes(4).toString("hex");
  const course = { deploymentId: "bench", contextId: `bench-${run}`, title: "Statistics bench" };
  const registration = { issuer: "https://lms.bench.example", clientId: "bench" };
  const ta = await createSession(db, {
    registration,
    user: { subject: `ta-${run}`, displayName: "Bench TA" },
    course,
    role: "ta",
  });
  const placement = await db.resourceLink.create({
    data: { courseId: ta.courseId, resourceLinkId: `bench-${run}`, kind: "quiz", title: "Bench", quizId: QUIZ },
  });
  const versionId = await currentQuizVersionId(db, QUIZ);
  const { quiz, maxScore } = await quizVersion(db, versionId);
  await db.user.createMany({
    data: Array.from({ length: STUDENTS }, (_, i) => ({
      ...registration,
      subject: `student-${run}-${i}`,
      displayName: `Student ${i}`,
    })),
  });
  const users = await db.user.findMany({
    where: { subject: { startsWith: `student-${run}-` } },
    select: { id: true },
  });
  await db.enrollment.createMany({
    data: users.map((u) => ({ userId: u.id, courseId: ta.courseId, role: "student" })),
  });
  await db.studentTag.createMany({
    data: users.map((u, i) => ({ courseId: ta.courseId, userId: u.id, tag: i % 3 ? "novice" : "familiar" })),
  });
  await db.attempt.createMany({
    data: users.map((u) => ({
      resourceLinkId: placement.id,
      userId: u.id,
      quizVersionId: versionId,
      number: 1,
      seed: Math.floor(random() * 2 ** 31),
      maxScore,
    })),
  });
  const attempts = await db.attempt.findMany({ where: { resourceLinkId: placement.id }, select: { id: true } });
  const answerOf = (q: Question) => {
    switch (q.kind) {
      case "single-choice":
        return { kind: q.kind, optionId: random() < 0.7 ? q.correct : pick(q.options).id };
      case "multiple-choice":
        return {
          kind: q.kind,
          optionIds: random() < 0.6 ? q.correct : q.options.filter(() => random() < 0.5).map((o) => o.id),
        };
      case "text":
        return { kind: q.kind, text: pick(["Ray casting", "Marching cubes", "The gradient", "I do not know"]) };
      case "parameter-task":
        return { kind: q.kind, params: random() < 0.5 ? q.reference : q.scene.initial };
    }
  };
  await db.answer.createMany({
    data: attempts.flatMap((a) =>
      quiz.questions.map((q) => ({ attemptId: a.id, questionId: q.id, version: 1, value: answerOf(q) })),
    ),
  });
  const started = Date.now();
  let next = 0;
  const worker = async () => {
    for (let i = next++; i < attempts.length; i = next++) {
      const attemptId = attempts[i]!.id;
      await submitAttempt(db, attemptId, "student");
      await db.$transaction(async (tx) => {
        await lockAttempt(tx, attemptId);
        for (const q of quiz.questions) {
          if (q.kind === "text") {
            const points = someOf(q.points);
            await writeScore(
              tx,
              { attemptId, questionId: q.id, maxPoints: q.points },
              {
                status: "graded",
                points,
                source: "staff",
                criteria: [],
                feedback: "",
                answerVersion: 1,
                gradedById: ta.userId,
              },
              { source: "staff", byUserId: ta.userId, reason: "bench" },
            );
          } else if (q.kind === "parameter-task") {
            const criteria = q.rubric.criteria.map((c) => ({
              id: c.id,
              label: c.label,
              points: pick([0, c.points, c.points, Math.round(c.points / 2)]),
              maxPoints: c.points,
              comment: "",
              pending: false,
            }));
            const points = criteria.reduce((n, c) => n + c.points, 0);
            await writeScore(
              tx,
              { attemptId, questionId: q.id, maxPoints: q.points },
              {
                status: "graded",
                points,
                source: "grader",
                criteria,
                feedback: "",
                answerVersion: 1,
                gradedById: null,
              },
              { source: "grader", reason: "bench" },
            );
          }
        }
        await refreshTotal(tx, attemptId);
      });
    }
  };
  await Promise.all(Array.from({ length: 4 }, worker));
  log(
    `class of ${STUDENTS} x ${quiz.questions.length} questions submitted and scored in ${((Date.now() - started) / 1000).toFixed(1)} s`,
  );
  return { placementId: placement.id, cookie: `vv_session=${ta.token}` };
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

async function timeRoute(placementId: string, cookie: string, query: string) {
  const times: number[] = [];
  let bytes = 0;
  for (let i = 0; i <= RUNS; i++) {
    const t = performance.now();
    const res = await fetch(`${server.url}/api/placements/${placementId}/statistics${query}`, { headers: { cookie } });
    const text = await res.text();
    if (res.status !== 200) throw new Error(`statistics answered ${res.status}: ${text.slice(0, 500)}`);
    // The first call warms the quiz cache and the query plans; it is reported apart.
    if (i > 0) times.push(performance.now() - t);
    bytes = text.length;
  }
  return { median: median(times), max: Math.max(...times), bytes };
}

try {
  const { placementId, cookie } = await makeClass();
  const placement = await db.resourceLink.findUniqueOrThrow({ where: { id: placementId } });
  const row = { id: placement.id, courseId: placement.courseId, title: placement.title, quizId: QUIZ, settings: {} };
  const loads: number[] = [];
  const computes: number[] = [];
  for (let i = 0; i <= RUNS; i++) {
    const t0 = performance.now();
    const { quiz, rows } = await loadStatisticsRows(db, row, "last");
    const t1 = performance.now();
    JSON.stringify(groupStatistics(quiz.questions, rows, { key: "all", label: "All students" }));
    const t2 = performance.now();
    if (i > 0) {
      loads.push(t1 - t0);
      computes.push(t2 - t1);
    }
  }
  const plain = await timeRoute(placementId, cookie, "");
  const split = await timeRoute(placementId, cookie, "?group=tags");
  const csv = await timeRoute(placementId, cookie, "?group=tags&format=csv&table=questions");
  log(
    `${STUDENTS} students x 21 questions, median of ${RUNS} runs after a warm-up; budget ${BUDGET_MS} ms for the route`,
  );
  log("| Request | Median | Slowest | Reply | Within 2 s |");
  log("|---|---|---|---|---|");
  for (const [name, r] of [
    ["GET .../statistics (all figures, JSON)", plain],
    ["GET .../statistics?group=tags (all + 2 groups)", split],
    ["GET .../statistics?group=tags&format=csv", csv],
  ] as const)
    log(
      `| ${name} | ${r.median.toFixed(0)} ms | ${r.max.toFixed(0)} ms | ${(r.bytes / 1024).toFixed(0)} KiB | ${r.max <= BUDGET_MS ? "yes" : "NO"} |`,
    );
  log(
    `in this process: loading the rows ${median(loads).toFixed(0)} ms, computing every figure and JSON ${median(computes).toFixed(0)} ms`,
  );
} finally {
  await db.$disconnect();
  server.process.kill("SIGTERM");
  await server.exited;
  await database.drop();
}
