// The grading service against a real server, Postgres and Debian's Chromium: a submitted attempt's parameter
// answers are re-rendered and scored per criterion with a sentence each, with the student's render, the reference
// and their difference kept as content-addressed images (the reference once for every student); a person's score
// is never replaced; a manual criterion leaves the question for review; failures end with a reason from the
// fixed list, retried only where that can help, and staff can retry them.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { GradingStatus, ParameterTask, StaffAttemptView } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { testCourse, type TestCourse } from "../testing/course.ts";
import {
  PARAMETER_TASKS,
  initialAnswer,
  queueSettled,
  referenceAnswer,
  startTestWorker,
  submitTasks,
  waitFor,
  type TestWorker,
} from "../testing/grading.ts";
import { decodePng } from "../testing/png.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { ReferenceCache, gradeAnswer } from "./grade-answer.ts";
import { createGradingRenderer } from "./render-pool-renderer.ts";

let server: TestServer;
let course: TestCourse;
let worker: TestWorker | null = null;

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "grader");
  await server.ctx.db().gradingJob.deleteMany({}); // this file owns the queue while it runs
});
afterAll(async () => {
  await worker?.close();
  await server?.close();
});

const db = () => server.ctx.db();
const scoreOf = (attemptId: string, questionId: string) =>
  db().questionScore.findUniqueOrThrow({ where: { attemptId_questionId: { attemptId, questionId } } });
const automaticPoints = (t: ParameterTask) =>
  t.rubric.criteria.filter((c) => c.kind !== "manual").reduce((n, c) => n + c.points, 0);

describe("the grader", () => {
  let referenceAttempt: string;
  let initialAttempt: string;

  it("scores every parameter answer per criterion, with a sentence each and three images", async () => {
    const a = await submitTasks(server, course, "Rhea Reference", referenceAnswer);
    const b = await submitTasks(server, course, "Ian Initial", initialAnswer);
    referenceAttempt = a.attemptId;
    initialAttempt = b.attemptId;
    worker = startTestWorker(server);
    await queueSettled(server, [a.attemptId, b.attemptId]);

    const { questions } = await quizVersion(
      db(),
      (await db().attempt.findUniqueOrThrow({ where: { id: a.attemptId } })).quizVersionId,
    );
    for (const id of PARAMETER_TASKS) {
      const task = questions.get(id) as ParameterTask;
      const ref = await scoreOf(a.attemptId, id);
      const ini = await scoreOf(b.attemptId, id);
      expect(ref.source, id).toBe("grader");
      expect(ref.status, id).toBe(task.rubric.criteria.some((c) => c.kind === "manual") ? "needs_review" : "graded");
      expect(ref.points!, id).toBeGreaterThanOrEqual(0.9 * automaticPoints(task));
      expect(ini.points!, id).toBeLessThan(ref.points!);
      const criteria = ref.criteria as { id: string; comment: string; pending: boolean }[];
      expect(criteria.map((c) => c.id)).toEqual(task.rubric.criteria.map((c) => c.id));
      for (const c of criteria) expect(c.comment.length, `${id}/${c.id}`).toBeGreaterThan(10);
      const images = ref.images as Record<string, string>;
      for (const name of ["student", "reference", "difference"]) {
        const row = await db().gradingImage.findUniqueOrThrow({ where: { hash: images[name]! } });
        const png = decodePng(row.png);
        expect([png.width, png.height], `${id} ${name}`).toEqual([128, 128]);
      }
      // The reference render is the same for every student: one content-addressed image.
      expect((ini.images as Record<string, string>).reference).toBe(images.reference);
      // The reference answer renders exactly as the reference.
      expect(images.student, id).toBe(images.reference);
    }
    // Q8's "natural colors" is for a person: the question waits for review and the attempt has no total yet.
    const q8 = await scoreOf(a.attemptId, "q8");
    expect((q8.criteria as { id: string; pending: boolean }[]).find((c) => c.id === "natural")?.pending).toBe(true);
    expect((await db().attempt.findUniqueOrThrow({ where: { id: a.attemptId } })).score).toBeNull();
    // Each question's first grader score is one entry of its history.
    expect(
      await db().scoreChange.count({
        where: { attemptId: a.attemptId, source: "grader", questionId: { in: PARAMETER_TASKS } },
      }),
    ).toBe(PARAMETER_TASKS.length);
    const jobs = await db().gradingJob.findMany({ where: { attemptId: a.attemptId } });
    expect(jobs.every((j) => j.status === "done" && j.tries === 1 && j.finishedAt !== null)).toBe(true);
    const timings = jobs[0]!.timings as Record<string, number>;
    for (const phase of ["wait", "load", "render", "score", "encode", "total"])
      expect(typeof timings[phase]).toBe("number");
  });

  it("shows staff the images at once and the student only after release, each as a PNG", async () => {
    const ta = await course.member("Tara TA", "ta");
    const review = (await ta.call<StaffAttemptView>("GET", `/api/attempts/${referenceAttempt}/review`)).body;
    const q6 = review.scores.find((s) => s.questionId === "q6")!;
    expect(q6.job).toMatchObject({ state: "done", reason: null });
    expect(q6.images).toMatchObject({ mode: "dvr", width: 128, height: 128 });
    expect(q6.images!.similarity).toBeCloseTo(1, 6);
    for (const url of [q6.images!.student, q6.images!.reference, q6.images!.difference]) {
      const res = await server.fetch(url, { headers: { cookie: ta.cookie! } });
      expect(res.status).toBe(200);
      expect(res.headers.get("content-type")).toBe("image/png");
      expect(res.headers.get("cache-control")).toContain("immutable");
      const again = await server.fetch(url, {
        headers: { cookie: ta.cookie!, "if-none-match": res.headers.get("etag")! },
      });
      expect(again.status).toBe(304);
    }
    const student = (await db().attempt.findUniqueOrThrow({ where: { id: referenceAttempt }, include: { user: true } }))
      .user;
    const owner = await course.member(student.displayName, "student");
    expect((await server.fetch(q6.images!.student, { headers: { cookie: owner.cookie! } })).status).toBe(403);
    const other = await course.member("Nosy Neighbour", "student");
    expect((await server.fetch(q6.images!.student, { headers: { cookie: other.cookie! } })).status).toBe(404);
  });

  it("gives byte-identical images and the same scores for the same parameters, in a fresh browser", async () => {
    const { questions } = await quizVersion(
      db(),
      (await db().attempt.findUniqueOrThrow({ where: { id: initialAttempt } })).quizVersionId,
    );
    const q20 = questions.get("q20") as ParameterTask;
    const fresh = createGradingRenderer({ size: 128, timeoutMs: 120_000 });
    try {
      const graded = await gradeAnswer(q20, q20.scene.initial, {
        renderer: fresh,
        references: new ReferenceCache(),
        size: 128,
      });
      const stored = await scoreOf(initialAttempt, "q20");
      expect(graded.images.student.hash).toBe((stored.images as Record<string, string>).student);
      expect(graded.images.reference.hash).toBe((stored.images as Record<string, string>).reference);
      expect(graded.points).toBe(stored.points);
    } finally {
      await fresh.close();
    }
  });

  it("never replaces a person's score, and still keeps the grader's images of the answer", async () => {
    await worker!.stop();
    const c = await submitTasks(server, course, "Hana Handscored", referenceAnswer);
    const ta = await course.member("Tara TA", "ta");
    expect(
      (await ta.call("PUT", `/api/attempts/${c.attemptId}/scores/q6`, { points: 42, feedback: "Leaves too faint." }))
        .status,
    ).toBe(200);
    worker = startTestWorker(server);
    await queueSettled(server, [c.attemptId]);
    const q6 = await scoreOf(c.attemptId, "q6");
    expect(q6).toMatchObject({ source: "staff", points: 42, status: "graded", feedback: "Leaves too faint." });
    expect((q6.images as Record<string, string>).student).toMatch(/^[0-9a-f]{64}$/);
    const history = await db().scoreChange.findMany({ where: { attemptId: c.attemptId, questionId: "q6" } });
    expect(history.map((h) => h.source)).toEqual(["staff"]);
  });
});

describe("failures", () => {
  let dataDir: string;
  beforeAll(() => {
    dataDir = mkdtempSync(join(tmpdir(), "vv-no-datasets-"));
  });
  afterAll(() => rmSync(dataDir, { recursive: true, force: true }));

  it("ends an answer that is not valid as invalid-submission at once, and staff can retry it", async () => {
    await worker?.close();
    worker = null;
    const d = await submitTasks(server, course, "Tom Tampered", referenceAnswer);
    // An answer that changed after its checks (a bug elsewhere, or an edited database) names another data set.
    const answer = await db().answer.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId: d.attemptId, questionId: "q10" } },
    });
    const value = answer.value as { params: { dataset: { id: string } } };
    value.params.dataset.id = "bonsai";
    await db().answer.update({
      where: { attemptId_questionId: { attemptId: d.attemptId, questionId: "q10" } },
      data: { value },
    });
    worker = startTestWorker(server);
    await queueSettled(server, [d.attemptId]);
    const job = await db().gradingJob.findFirstOrThrow({ where: { attemptId: d.attemptId, questionId: "q10" } });
    expect(job).toMatchObject({ status: "failed", reason: "invalid-submission", tries: 1 });
    expect(job.detail).toMatch(/about data set fuel, not bonsai/);
    expect((await scoreOf(d.attemptId, "q10")).status).toBe("pending");

    const ta = await course.member("Tara TA", "ta");
    const status = (await ta.call<GradingStatus>("GET", `/api/placements/${course.placementId}/grading`)).body;
    expect(status.failedJobs.find((f) => f.job.id === job.id)).toMatchObject({
      questionId: "q10",
      job: { reason: "invalid-submission", state: "failed" },
    });
    expect(status.workersAlive).toBeGreaterThanOrEqual(0);
    const retried = await ta.call<{ retried: number }>("POST", `/api/grading-jobs/${job.id}/retry`);
    expect(retried.body).toEqual({ retried: 1 });
    await waitFor("the retried job to fail again", async () => {
      const j = await db().gradingJob.findUniqueOrThrow({ where: { id: job.id } });
      return j.status === "failed" && j.tries === 1;
    });
  });

  it("ends a data set that is not installed as dataset-missing without retries", async () => {
    await worker?.close();
    const e = await submitTasks(server, course, "Dee Missing", (t) => (t.id === "q18" ? t.reference : null));
    worker = startTestWorker(server, { datasetsRoot: dataDir, id: "no-datasets" });
    await queueSettled(server, [e.attemptId]);
    const job = await db().gradingJob.findFirstOrThrow({ where: { attemptId: e.attemptId, questionId: "q18" } });
    expect(job).toMatchObject({ status: "failed", reason: "dataset-missing", tries: 1 });
  });

  it("retries a render that runs out of time with backoff, then fails it as timeout", async () => {
    await worker?.close();
    const f = await submitTasks(server, course, "Tim Timeout", (t) => (t.id === "q20" ? t.reference : null));
    worker = startTestWorker(server, { timeoutMs: 30, size: 512, id: "impatient" });
    await queueSettled(server, [f.attemptId]);
    const job = await db().gradingJob.findFirstOrThrow({ where: { attemptId: f.attemptId, questionId: "q20" } });
    expect(job).toMatchObject({ status: "failed", reason: "timeout", tries: 3 });
    expect(job.runAfter.getTime()).toBeGreaterThan(job.createdAt.getTime()); // it waited before retrying
    await worker.close();
    worker = null;
  });

  it("ends a job whose worker died on its last try as worker-lost", async () => {
    const g = await submitTasks(server, course, "Wanda Lost", (t) => (t.id === "q10" ? t.reference : null));
    const job = await db().gradingJob.findFirstOrThrow({ where: { attemptId: g.attemptId } });
    await db().gradingJob.update({
      where: { id: job.id },
      data: { status: "running", tries: 3, lockedBy: "dead", leaseUntil: new Date(Date.now() - 1000) },
    });
    worker = startTestWorker(server);
    await queueSettled(server, [g.attemptId]);
    expect(await db().gradingJob.findUniqueOrThrow({ where: { id: job.id } })).toMatchObject({
      status: "failed",
      reason: "worker-lost",
    });
  });
});
