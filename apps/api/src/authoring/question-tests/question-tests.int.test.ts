// "Test this question" and "Score past answers" through the real grader (a worker in this process with Debian's
// Chromium, as the grader's own tests run it): a shipped task's validity set comes out fair with exactly its rows
// and the reference scored as gradeAnswer scores it; a rubric that pays for doing nothing comes out unfair; a
// drafted rubric on a student's submitted answer gives its new points beside the current ones and writes no score;
// an invalid question is refused with its issues; `stale` follows the stored draft.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import {
  QUIZ_SCHEMA_VERSION,
  type ParameterTask,
  type QuestionTest,
  type QuestionTestList,
  type Quiz,
} from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { ReferenceCache, gradeAnswer } from "../../grading/grade-answer.ts";
import { parseQuizYaml, quizHash } from "../../quiz/load-yaml.ts";
import { testCourse, type TestCourse } from "../../testing/course.ts";
import {
  queueSettled,
  referenceAnswer,
  startTestWorker,
  submitTasks,
  waitFor,
  type TestWorker,
} from "../../testing/grading.ts";
import { startTestServer, type TestServer } from "../../testing/test-server.ts";

const root = fileURLToPath(new URL("../../../../../", import.meta.url));
const paper = parseQuizYaml(readFileSync(join(root, "quizzes/volumevisual-paper.yaml"), "utf8"), "paper.yaml");
/** Fuel is 64³: the quickest shipped task to render. */
const q10 = paper.questions.find((q): q is ParameterTask => q.id === "q10")!;
const SIZE = 128;

let server: TestServer;
let course: TestCourse;
let worker: TestWorker;
const db = () => server.ctx.db();

/** A published course quiz of this course holding only `task`, its draft the same. */
async function courseQuiz(id: string, task: ParameterTask): Promise<string> {
  const quiz: Quiz = { ...paper, id, title: `Quiz ${id}`, questions: [task] };
  const hash = quizHash(quiz);
  await db().quiz.create({
    data: {
      id,
      title: quiz.title,
      courseId: course.courseId,
      draft: quiz,
      draftUpdatedAt: new Date(),
      currentHash: hash,
      versions: { create: { contentHash: hash, schemaVersion: QUIZ_SCHEMA_VERSION, content: quiz, number: 1 } },
    },
  });
  return id;
}

const startTest = (quizId: string, kind: "validity" | "past_answers", question: unknown, questionId = "q10") =>
  course.instructor.call<QuestionTest>("POST", `/api/authoring/quizzes/${quizId}/tests`, {
    kind,
    questionId,
    question,
  });

async function finished(quizId: string, testId: string): Promise<QuestionTest> {
  return waitFor(
    `question test ${testId}`,
    async () => {
      const t = (await course.instructor.call<QuestionTest>("GET", `/api/authoring/quizzes/${quizId}/tests/${testId}`))
        .body;
      if (t.status === "failed") throw new Error(`the test failed: ${t.detail}`);
      return t.status === "done" ? t : null;
    },
    120_000,
  );
}

const groups = (t: QuestionTest) =>
  t.result!.rows.reduce<Record<string, number>>((n, r) => ({ ...n, [r.group]: (n[r.group] ?? 0) + 1 }), {});

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  course = await testCourse(server, "question-tests");
  // This file owns the test queue while it runs (another file's queued tests would run here first).
  await db().questionTest.deleteMany({});
  worker = startTestWorker(server, { id: "question-test-worker", size: SIZE });
});
afterAll(async () => {
  await worker?.close();
  await server?.close();
});

describe("Test this question", () => {
  it("grades a shipped task's validity set through the grader and finds it fair", async () => {
    const quizId = await courseQuiz("c-a5fair0001", q10);
    const started = await startTest(quizId, "validity", q10);
    expect(started.status).toBe(202);
    // The reference, 7 criteria broken, 3 slips (lighting -/+, sampling), the starting state, 4 random settings.
    expect([started.body.status, started.body.done, started.body.total]).toEqual(["queued", 0, 16]);

    const t = await finished(quizId, started.body.id);
    expect([t.done, t.total, t.result!.rows.length]).toEqual([16, 16, 16]);
    expect(groups(t)).toEqual({ reference: 1, broken: 7, perturbed: 3, start: 1, random: 4 });
    expect(t.result!.fair).toBe(true);
    expect(t.stale).toBe(false);

    const direct = await gradeAnswer(q10, q10.reference, {
      renderer: worker.renderer,
      references: new ReferenceCache(),
      size: SIZE,
    });
    const reference = t.result!.rows.find((r) => r.group === "reference")!;
    expect([reference.points, reference.percent]).toEqual([direct.points, (100 * direct.points) / 100]);
    expect(reference.criteria).toEqual(
      direct.criteria.map((c) => ({ criterionId: c.id, points: c.points, maxPoints: c.maxPoints })),
    );

    // Editing the stored draft's question makes the test stale; the list shows it, newest first.
    const edited = { ...q10, prompt: "Another prompt." };
    await db().quiz.update({ where: { id: quizId }, data: { draft: { ...paper, id: quizId, questions: [edited] } } });
    const again = await startTest(quizId, "validity", edited);
    const list = await course.instructor.call<QuestionTestList>(
      "GET",
      `/api/authoring/quizzes/${quizId}/tests?questionId=q10`,
    );
    expect(list.body.tests.map((x) => [x.id, x.stale])).toEqual([
      [again.body.id, false],
      [t.id, true],
    ]);
    await finished(quizId, again.body.id);
  });

  it("finds a rubric that pays for doing nothing unfair, with the rule it breaks", async () => {
    const unfair: ParameterTask = {
      ...q10,
      rubric: {
        criteria: [
          // The starting state's sampling rate (0.3) is in range: doing nothing earns these 80 points.
          {
            id: "sampling",
            kind: "parameter-range",
            label: "Any sampling rate",
            points: 80,
            parameter: "samplingRate",
            min: 0.1,
          },
          q10.rubric.criteria.find((c) => c.id === "image")!,
        ],
      },
    };
    const quizId = await courseQuiz("c-a5unfair01", unfair);
    const t = await finished(quizId, (await startTest(quizId, "validity", unfair)).body.id);
    expect(groups(t)).toEqual({ reference: 1, broken: 2, perturbed: 3, start: 1, random: 4 });
    expect(t.result!.fair).toBe(false);
    const start = t.result!.rows.find((r) => r.group === "start")!;
    expect(start.percent).toBeGreaterThan(80);
    expect(start.warning).toBe(
      `the starting state (nothing done) earns ${Math.round(start.percent * 10) / 10}%, over 70%`,
    );
    expect(t.result!.warnings).toContain(start.warning);
  });

  it("lets a student's answer that comes due while a test runs be graded first", async () => {
    const q6 = paper.questions.find((q): q is ParameterTask => q.id === "q6")!;
    const testedQuiz = await courseQuiz("c-a5slow0001", q6);
    const running = (await startTest(testedQuiz, "validity", q6, "q6")).body;
    await waitFor("the test to be under way", async () => {
      const t = await db().questionTest.findUniqueOrThrow({ where: { id: running.id } });
      return t.status === "running" && t.done >= 1;
    });
    const studentsQuiz = await courseQuiz("c-a5prio0001", q10);
    const placement = await db().resourceLink.create({
      data: { courseId: course.courseId, resourceLinkId: "a5-prio", kind: "quiz", title: "Prio", quizId: studentsQuiz },
    });
    const submitted = await submitTasks(server, { ...course, placementId: placement.id }, "Sam Soon", referenceAnswer);
    await queueSettled(server, [submitted.attemptId]);
    const test = await db().questionTest.findUniqueOrThrow({ where: { id: running.id } });
    expect(test.status).toBe("running");
    expect(test.done).toBeLessThan(test.total);
    await finished(testedQuiz, running.id);
  });

  it("refuses a question that is not valid, naming its issues", async () => {
    const quizId = await courseQuiz("c-a5invalid1", q10);
    const { reference: _r, ...noReference } = q10;
    const res = await startTest(quizId, "validity", noReference);
    expect(res.status).toBe(422);
    const error = (res.body as unknown as { error: { code: string; details: { issues: { path: unknown[] }[] } } })
      .error;
    expect(error.code).toBe("invalid_question");
    expect(error.details.issues.map((i) => i.path)).toEqual([["reference"]]);
    expect(await db().questionTest.count({ where: { quizId } })).toBe(0);
  });
});

describe("Score past answers", () => {
  it("scores a submitted answer with the drafted rubric beside its current points, and writes no score", async () => {
    const quizId = await courseQuiz("c-a5past0001", q10);
    const placement = await db().resourceLink.create({
      data: { courseId: course.courseId, resourceLinkId: "a5-past", kind: "quiz", title: "Past", quizId },
    });
    const submitted = await submitTasks(server, { ...course, placementId: placement.id }, "Pat Past", referenceAnswer);
    await queueSettled(server, [submitted.attemptId]);
    const scores = () =>
      db().questionScore.findMany({ where: { attemptId: submitted.attemptId }, orderBy: { questionId: "asc" } });
    const before = await scores();
    expect(before.map((s) => [s.questionId, s.points])).toEqual([["q10", 100]]);
    const changes = await db().scoreChange.count({ where: { attemptId: submitted.attemptId } });

    // The drafted rubric wants a sampling rate of 4 or more; the answer's 3 loses that criterion's 20 points.
    const drafted: ParameterTask = {
      ...q10,
      rubric: {
        criteria: q10.rubric.criteria.map((c) =>
          c.id === "sampling" && c.kind === "parameter-range" ? { ...c, min: 4 } : c,
        ),
      },
    };
    const t = await finished(quizId, (await startTest(quizId, "past_answers", drafted)).body.id);
    expect(t.result!.rows.map((r) => [r.group, r.label, r.points, r.currentPoints])).toEqual([
      ["past", "Pat Past, attempt 1", 80, 100],
    ]);
    expect(t.result!.rows[0]!.criteria.find((c) => c.criterionId === "sampling")).toEqual({
      criterionId: "sampling",
      points: 0,
      maxPoints: 20,
    });
    expect(await scores()).toEqual(before);
    expect(await db().scoreChange.count({ where: { attemptId: submitted.attemptId } })).toBe(changes);
  });

  it("has nothing to score in a quiz without answers", async () => {
    const quizId = await courseQuiz("c-a5empty001", q10);
    const t = await finished(quizId, (await startTest(quizId, "past_answers", q10)).body.id);
    expect([t.total, t.result!.rows, t.result!.warnings]).toEqual([0, [], []]);
  });
});
