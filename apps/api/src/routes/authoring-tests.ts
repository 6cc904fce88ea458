// "Test this question" and "Score past answers" of a drafted parameter task (authoring/question-tests/): start a
// test, list a question's tests, read one while it runs. Instructors only, on their own course's quizzes.
import { NewQuestionTestSchema, QuestionTestListSchema, QuestionTestSchema } from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import { getQuestionTest, listQuestionTests, startQuestionTest } from "../authoring/question-tests/tests.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { named } from "../http/openapi.ts";

for (const [schema, id] of [
  [QuestionTestSchema, "QuestionTest"],
  [QuestionTestListSchema, "QuestionTestList"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

const Quiz = z.object({ quizId: z.string().min(1).max(64) });
const QuizTest = Quiz.extend({ testId: z.uuid() });
const ListQuery = z.object({ questionId: z.string().min(1).max(64).optional() });

export function authoringTestRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/quizzes/:quizId/tests",
    tag: "authoring",
    summary: "Run a drafted parameter task's validity set, or its rubric on past answers, through the grader",
    description:
      "Queues the test for the grading workers, which run it when no student's answer is due. 422 when the question is not a valid parameter task.",
    access: ["instructor"],
    params: Quiz,
    body: NewQuestionTestSchema,
    responses: { 202: QuestionTestSchema },
    errors: [400, 404, 409, 422],
    handler: async ({ auth, params, body }) => ({
      status: 202 as const,
      body: await startQuestionTest(db(), auth, params.quizId, body),
    }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/authoring/quizzes/:quizId/tests",
    tag: "authoring",
    summary: "A quiz's question tests (of one question with ?questionId=), newest first",
    access: ["instructor"],
    params: Quiz,
    query: ListQuery,
    responses: { 200: QuestionTestListSchema },
    errors: [400, 404],
    handler: async ({ auth, params, query }) => ({
      status: 200 as const,
      body: { tests: await listQuestionTests(db(), auth, params.quizId, query.questionId) },
    }),
  });
  defineRoute(ctx, router, {
    method: "get",
    path: "/authoring/quizzes/:quizId/tests/:testId",
    tag: "authoring",
    summary: "One question test: its progress while it runs, its table once done",
    access: ["instructor"],
    params: QuizTest,
    responses: { 200: QuestionTestSchema },
    errors: [400, 404],
    handler: async ({ auth, params }) => ({
      status: 200 as const,
      body: await getQuestionTest(db(), auth, params.quizId, params.testId),
    }),
  });
  return router;
}
