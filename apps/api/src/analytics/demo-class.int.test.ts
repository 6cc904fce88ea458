// The demo class on a real Postgres: 19 synthetic students with submitted attempts (choice questions scored at
// submit, text answers by "Sample TA", parameter answers queued for the grader), survey responses, the staff tag;
// running it again adds nothing; a grader's score left for review gets its manual criterion from the seed; the
// command says "synthetic"; reset removes the students and what is theirs.
import { spawn } from "node:child_process";
import { fileURLToPath } from "node:url";
import type { CriterionResult, ParameterTask } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { DEV_REGISTRATION } from "../auth/demo-course.ts";
import { closeDb, createDb, type Db } from "../db/client.ts";
import { lockAttempt, refreshTotal, writeScore } from "../quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { finishDemoReviews, resetDemoClass, seedDemoClass, type DemoClassSummary } from "./demo-class.ts";
import { DEMO_TAG } from "./demo-class-plan.ts";

let db: Db;
let first: DemoClassSummary;

beforeAll(async () => {
  db = createDb(inject("databaseUrl"), { poolSize: 4 });
  await resetDemoClass(db);
  first = await seedDemoClass(db);
});
afterAll(async () => {
  await resetDemoClass(db);
  await closeDb(db);
});

async function demoCounts(placementId: string) {
  const students = await db.user.findMany({
    where: { issuer: DEV_REGISTRATION.issuer, displayName: { startsWith: "Sample student " } },
    select: { id: true },
  });
  const ids = students.map((s) => s.id);
  const attempts = await db.attempt.findMany({
    where: { resourceLinkId: placementId, userId: { in: ids } },
    select: { id: true, status: true },
  });
  const attemptIds = attempts.map((a) => a.id);
  return {
    students: ids.length,
    enrolledAsStudents: await db.enrollment.count({ where: { userId: { in: ids }, role: "student" } }),
    attempts: attempts.length,
    submitted: attempts.filter((a) => a.status === "submitted").length,
    answers: await db.answer.count({ where: { attemptId: { in: attemptIds } } }),
    scores: await db.questionScore.count({ where: { attemptId: { in: attemptIds } } }),
    staffScores: await db.questionScore.count({ where: { attemptId: { in: attemptIds }, source: "staff" } }),
    autoScores: await db.questionScore.count({ where: { attemptId: { in: attemptIds }, source: "auto" } }),
    gradingJobs: await db.gradingJob.count({ where: { attemptId: { in: attemptIds } } }),
    responses: await db.surveyResponse.count({ where: { resourceLinkId: placementId, userId: { in: ids } } }),
    completions: await db.surveyCompletion.count({ where: { resourceLinkId: placementId, userId: { in: ids } } }),
    tags: await db.studentTag.count({ where: { userId: { in: ids }, tag: DEMO_TAG } }),
    sessions: await db.session.count({ where: { userId: { in: ids } } }),
  };
}

describe("the demo class", () => {
  it("makes 19 synthetic students with submitted attempts, survey responses and the tag on 11", async () => {
    expect(first).toMatchObject({
      students: 19,
      submitted: 19,
      surveyResponses: 19,
      tagged: 11,
      // Six text questions of 19 students.
      scoredByStaff: 114,
      waitingForGrader: 133,
      failedGrading: 0,
    });
    expect(await demoCounts(first.placementId)).toEqual({
      students: 19,
      enrolledAsStudents: 19,
      attempts: 19,
      submitted: 19,
      answers: 19 * 21,
      scores: 19 * 21,
      staffScores: 19 * 6,
      autoScores: 19 * 8,
      gradingJobs: 19 * 7,
      responses: 19,
      completions: 19,
      tags: 11,
      // Nobody holds a token of the synthetic students.
      sessions: 0,
    });
    const survey = await db.placementSurvey.findUniqueOrThrow({ where: { resourceLinkId: first.placementId } });
    expect({ id: survey.surveyId, position: survey.position, anonymous: survey.anonymous }).toEqual({
      id: "volumevisual-paper",
      position: "after",
      anonymous: false,
    });
  });

  it("stores answers the real choice scoring scores at the planned marks, and the TA's text marks", async () => {
    const rows = await db.$queryRaw<{ familiar: boolean; q: string; mean: number; n: number }[]>`
      SELECT (u."displayName" <= 'Sample student 11') AS familiar, s."questionId" AS q, avg(s.points)::float AS mean,
             count(*)::int AS n
      FROM "QuestionScore" s JOIN "Attempt" a ON a.id = s."attemptId" JOIN "User" u ON u.id = a."userId"
      WHERE a."resourceLinkId" = ${first.placementId}::uuid AND s."questionId" IN ('q2', 'q7', 'q13', 'q4')
        -- Other test files sign people in to the same demo course and may take the same quiz meanwhile.
        AND u.issuer = ${DEV_REGISTRATION.issuer} AND u."displayName" LIKE 'Sample student %'
      GROUP BY 1, 2 ORDER BY 2, 1 DESC`;
    expect(rows.map((r) => [r.q, r.familiar, r.n, Number(r.mean.toFixed(2))])).toEqual([
      ["q13", true, 11, 100],
      ["q13", false, 8, 62.5],
      ["q2", true, 11, 72.73],
      ["q2", false, 8, 50],
      ["q4", true, 11, 90],
      ["q4", false, 8, 75],
      ["q7", true, 11, 100],
      ["q7", false, 8, 75],
    ]);
    const synthetic = await db.user.findMany({
      where: { issuer: DEV_REGISTRATION.issuer, displayName: { startsWith: "Sample student " } },
      select: { id: true },
    });
    const background = await db.surveyResponse.findMany({
      where: { resourceLinkId: first.placementId, userId: { in: synthetic.map((u) => u.id) } },
      select: { answers: true },
    });
    const said = background.map((r) => (r.answers as Record<string, unknown>)["visualization-course"]);
    expect([said.filter((a) => a === "yes").length, said.filter((a) => a === "no").length]).toEqual([11, 8]);
  });

  it("adds nothing when run again", async () => {
    const before = await demoCounts(first.placementId);
    const again = await seedDemoClass(db);
    expect(again).toMatchObject({
      placementId: first.placementId,
      submitted: 0,
      surveyResponses: 0,
      tagged: 0,
      scoredByStaff: 0,
    });
    expect(await demoCounts(first.placementId)).toEqual(before);
  });

  it("scores the manual criterion of a parameter answer the grader left for review, keeping the grader's points", async () => {
    const { quiz } = await quizVersion(db, await currentQuizVersionId(db, "volumevisual-paper"));
    const q8 = quiz.questions.find((q): q is ParameterTask => q.id === "q8" && q.kind === "parameter-task")!;
    const attemptId = first.attemptIds[0]!;
    // What the grader writes for q8: every criterion but the manual one scored, the question left for review.
    const criteria: CriterionResult[] = q8.rubric.criteria.map((c) => ({
      id: c.id,
      label: c.label,
      points: c.kind === "manual" ? 0 : c.id === "upright" ? 12.5 : c.points,
      maxPoints: c.points,
      comment: "",
      pending: c.kind === "manual",
    }));
    await db.$transaction(async (tx) => {
      await lockAttempt(tx, attemptId);
      await writeScore(
        tx,
        { attemptId, questionId: "q8", maxPoints: 100 },
        {
          status: "needs_review",
          points: 72.5,
          source: "grader",
          criteria,
          feedback: "",
          answerVersion: 1,
          gradedById: null,
        },
        { source: "grader", reason: "test" },
      );
      await refreshTotal(tx, attemptId);
    });
    expect(await finishDemoReviews(db)).toBe(1);
    const score = await db.questionScore.findUniqueOrThrow({
      where: { attemptId_questionId: { attemptId, questionId: "q8" } },
    });
    // Sample student 01 is in the lower 30% of the familiar group on q8: half of the manual criterion's 10 points.
    expect({ status: score.status, source: score.source, points: score.points }).toEqual({
      status: "graded",
      source: "staff",
      points: 77.5,
    });
    expect((score.criteria as CriterionResult[]).map((c) => [c.id, c.points])).toEqual([
      ["upright", 12.5],
      ["size", 20],
      ["skin", 20],
      ["brain", 20],
      ["natural", 5],
    ]);
    expect(await finishDemoReviews(db)).toBe(0);
  });

  it("says the class exists and that its students are synthetic when the command runs again", async () => {
    const cli = fileURLToPath(new URL("./demo-class-cli.ts", import.meta.url));
    const out = await new Promise<{ code: number | null; stdout: string }>((done) => {
      const child = spawn(process.execPath, ["--import", "tsx", cli, "--no-grade"], {
        env: { ...process.env, DATABASE_URL: inject("databaseUrl"), LOG_LEVEL: "warn" },
        stdio: ["ignore", "pipe", "inherit"],
      });
      let stdout = "";
      child.stdout.on("data", (d: Buffer) => (stdout += d.toString()));
      child.on("exit", (code) => done({ code, stdout }));
    });
    expect(out.code).toBe(0);
    expect(out.stdout).toContain("The demo class exists already (19 synthetic students); nothing new was added.");
    expect(out.stdout).toContain("These students are synthetic");
    expect(out.stdout).toContain(`/placements/${first.placementId}/statistics`);
  });

  it("removes the synthetic students with their attempts, responses and tags on reset", async () => {
    expect(await resetDemoClass(db)).toBe(19);
    expect(await demoCounts(first.placementId)).toMatchObject({
      students: 0,
      attempts: 0,
      responses: 0,
      completions: 0,
      tags: 0,
    });
    expect(await db.surveyCompletion.count({ where: { resourceLinkId: first.placementId } })).toBe(0);
  });
});
