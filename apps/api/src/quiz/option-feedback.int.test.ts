// The author's feedback on options (AuthoringOptionSchema.feedback) reaches the student only with the answer key:
// after release and once the key is revealed (quiz/reveal.ts), and then only for the options they chose. A running
// attempt, a submitted one not yet released, and a released one whose key is still hidden carry none of it.
import type { AttemptView, Quiz } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import type { Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { currentQuizVersionId, quizVersion } from "./quiz-store.ts";

const QUIZ_ID = `option-feedback-${Date.now()}`;
let server: TestServer;
let course: TestCourse;
let student: Client;

const choice = {
  id: "q1",
  kind: "single-choice",
  points: 10,
  prompt: "Which transfer function shows the bone?",
  figures: [],
  options: [
    { id: "a", text: "The red one", feedback: "SECRET-A: red is the skin here." },
    { id: "b", text: "The white one", feedback: "SECRET-B: right, bone is dense." },
    { id: "c", text: "Neither" },
  ],
  correct: "b",
};
const multiple = {
  id: "q2",
  kind: "multiple-choice",
  points: 10,
  prompt: "Which are isosurface methods?",
  figures: [],
  partialCredit: "all-or-nothing",
  options: [
    { id: "a", text: "Marching cubes", feedback: "SECRET-MA: yes." },
    { id: "b", text: "Splatting", feedback: "SECRET-MB: no, that is direct." },
    { id: "c", text: "Dividing cubes", feedback: "SECRET-MC: yes." },
  ],
  correct: ["a", "c"],
};

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const db = server.ctx.db();
  const paper = await quizVersion(db, await currentQuizVersionId(db, PAPER_QUIZ));
  const quiz = {
    ...structuredClone(paper.quiz),
    id: QUIZ_ID,
    // Its own title: the e2e specs run on the same database and pick the paper quiz by its title.
    title: "Option feedback",
    settings: { ...paper.quiz.settings, attemptsAllowed: 2, dueAt: null },
    questions: [choice, multiple],
  } as unknown as Quiz;
  await db.quiz.create({ data: { id: QUIZ_ID, title: "Option feedback", currentHash: QUIZ_ID } });
  await db.quizVersion.create({ data: { quizId: QUIZ_ID, contentHash: QUIZ_ID, schemaVersion: 1, content: quiz } });
  course = await testCourse(server, "option-feedback");
  await db.resourceLink.update({ where: { id: course.placementId }, data: { quizId: QUIZ_ID } });
  student = await course.member("Olga Options", "student");
});
afterAll(async () => {
  await server?.close();
});

const view = async (attemptId: string) => (await student.call<AttemptView>("GET", `/api/attempts/${attemptId}`)).body;
const leaks = (v: AttemptView) => JSON.stringify(v).match(/SECRET-[A-Z]+|optionFeedback/g) ?? [];

async function answerAndSubmit(): Promise<string> {
  const started = await student.call<AttemptView>("POST", `/api/placements/${course.placementId}/attempts`);
  const id = started.body.attempt.id;
  for (const [q, value] of [
    ["q1", { kind: "single-choice", optionId: "a" }],
    ["q2", { kind: "multiple-choice", optionIds: ["a", "b"] }],
  ] as const)
    expect((await student.call("PUT", `/api/attempts/${id}/answers/${q}`, { version: 1, value })).status).toBe(200);
  expect(leaks(await view(id))).toEqual([]);
  expect((await student.call("POST", `/api/attempts/${id}/submit`)).status).toBe(200);
  return id;
}

describe("option feedback", () => {
  it("is sent only after release with the key revealed, for the options the student chose", async () => {
    const first = await answerAndSubmit();
    // Submitted, not released.
    expect(leaks(await view(first))).toEqual([]);
    expect((await course.instructor.call("POST", `/api/attempts/${first}/release`)).status).toBe(200);
    // Released, but a second attempt is still allowed, so the key (and the feedback) stay hidden.
    const released = await view(first);
    expect(released.results?.questions.map((q) => q.points)).toEqual([0, 0]);
    expect(leaks(released)).toEqual([]);

    const second = await answerAndSubmit();
    expect((await course.instructor.call("POST", `/api/attempts/${second}/release`)).status).toBe(200);
    // No attempt left: the key shows, and with it the feedback of the chosen options, in the options' order.
    const revealed = await view(second);
    expect(revealed.results?.questions.map((q) => [q.questionId, q.correctOptionIds, q.optionFeedback])).toEqual([
      ["q1", ["b"], [{ optionId: "a", feedback: "SECRET-A: red is the skin here." }]],
      [
        "q2",
        ["a", "c"],
        [
          { optionId: "a", feedback: "SECRET-MA: yes." },
          { optionId: "b", feedback: "SECRET-MB: no, that is direct." },
        ],
      ],
    ]);
    // The quiz itself never carries it, even now.
    expect(JSON.stringify(revealed.quiz)).not.toContain("SECRET-");
  });
});
