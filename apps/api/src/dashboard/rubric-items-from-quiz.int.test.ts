// A text question's authored rubric items (TextQuestion `rubricItems`) become the placement's rubric items the
// first time staff list them, exactly once: listing again, or two people listing at once, makes no second set,
// and after staff remove them all the list stays empty.
import type { Quiz, RubricState } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { PAPER_QUIZ, testCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";

const QUIZ_ID = `rubric-from-quiz-${Date.now()}`;
let server: TestServer;

const text = {
  id: "q1",
  kind: "text",
  points: 10,
  prompt: "Why does a transfer function need opacity?",
  figures: [],
  maxLength: 2000,
  rubricItems: [
    { points: 5, description: "Names occlusion", graderNote: "Also accept 'hiding'." },
    { points: 3, description: "Gives an example" },
    { points: -2, description: "Confuses opacity with color" },
  ],
};

beforeAll(async () => {
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl") });
  const db = server.ctx.db();
  const paper = await quizVersion(db, await currentQuizVersionId(db, PAPER_QUIZ));
  const quiz = { ...structuredClone(paper.quiz), id: QUIZ_ID, questions: [text] } as unknown as Quiz;
  await db.quiz.create({ data: { id: QUIZ_ID, title: "Rubric from quiz", currentHash: QUIZ_ID } });
  await db.quizVersion.create({ data: { quizId: QUIZ_ID, contentHash: QUIZ_ID, schemaVersion: 1, content: quiz } });
});
afterAll(async () => {
  await server?.close();
});

async function placement(label: string) {
  const course = await testCourse(server, label);
  await server.ctx.db().resourceLink.update({ where: { id: course.placementId }, data: { quizId: QUIZ_ID } });
  const list = () =>
    course.instructor.call<RubricState>("GET", `/api/placements/${course.placementId}/questions/q1/rubric-items`);
  return { course, list };
}

const shape = (s: RubricState) => s.items.map((i) => [i.position, i.points, i.description, i.graderNote]);

describe("rubric items from the quiz", () => {
  it("creates the authored items on the first listing, once, and not again after staff remove them all", async () => {
    const { course, list } = await placement("rubric-from-quiz");
    const first = await list();
    expect(first.status).toBe(200);
    expect(shape(first.body)).toEqual([
      [0, 5, "Names occlusion", "Also accept 'hiding'."],
      [1, 3, "Gives an example", ""],
      [2, -2, "Confuses opacity with color", ""],
    ]);
    expect(first.body.items.map((i) => i.versions.map((v) => [v.version, v.reason]))).toEqual([
      [[1, "from the quiz"]],
      [[1, "from the quiz"]],
      [[1, "from the quiz"]],
    ]);
    const again = await list();
    expect(again.body.items.map((i) => i.id)).toEqual(first.body.items.map((i) => i.id));

    for (const item of first.body.items) {
      const res = await course.instructor.call(
        "DELETE",
        `/api/placements/${course.placementId}/rubric-items/${item.id}`,
      );
      expect(res.status).toBe(204);
    }
    expect((await list()).body.items).toEqual([]);
    expect(await server.ctx.db().rubricItem.count({ where: { resourceLinkId: course.placementId } })).toBe(3);
  });

  it("seeds once when two people open the question at the same moment", async () => {
    const { course, list } = await placement("rubric-from-quiz-race");
    const replies = await Promise.all([list(), list(), list()]);
    expect(replies.map((r) => r.status)).toEqual([200, 200, 200]);
    expect(await server.ctx.db().rubricItem.count({ where: { resourceLinkId: course.placementId } })).toBe(3);
  });
});
