// The question test panel's calls to the API: start a test of the drafted question, list its tests, follow one
// while it runs (apps/api routes/authoring-tests.ts), and the course's placements of the quiz, for the links to
// their regrade previews. Replies are parsed with the shared schemas of packages/quiz-schema.
import {
  DraftIssueSchema,
  PlacementListSchema,
  QuestionTestListSchema,
  QuestionTestSchema,
  type DraftIssue,
  type NewQuestionTest,
  type QuestionTest,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import { callJson } from "../../lib/http/call-json.ts";
import { HttpError } from "../../lib/http/http-error.ts";

const enc = encodeURIComponent;
const tests = (quizId: string) => `/api/authoring/quizzes/${enc(quizId)}/tests`;

export const startQuestionTest = (quizId: string, request: NewQuestionTest): Promise<QuestionTest> =>
  callJson(QuestionTestSchema, "POST", tests(quizId), request);

export const fetchQuestionTests = async (quizId: string, questionId: string, signal?: AbortSignal) =>
  (await callJson(QuestionTestListSchema, "GET", `${tests(quizId)}?questionId=${enc(questionId)}`, undefined, signal))
    .tests;

export const fetchQuestionTest = (quizId: string, testId: string, signal?: AbortSignal): Promise<QuestionTest> =>
  callJson(QuestionTestSchema, "GET", `${tests(quizId)}/${enc(testId)}`, undefined, signal);

/** The course's placements (LMS links) of this quiz. */
export async function fetchQuizPlacements(quizId: string, signal?: AbortSignal) {
  const { placements } = await callJson(PlacementListSchema, "GET", "/api/placements", undefined, signal);
  return placements.filter((p) => p.quiz.id === quizId).map((p) => ({ id: p.id, title: p.title || p.quiz.title }));
}

const IssuesSchema = z.object({ issues: z.array(DraftIssueSchema) });

/** The issues of a question the server would not test (422 `invalid_question`), or null for any other error. */
export function invalidQuestionIssues(err: unknown): DraftIssue[] | null {
  if (!(err instanceof HttpError) || err.status !== 422) return null;
  const parsed = IssuesSchema.safeParse(err.details);
  return parsed.success ? parsed.data.issues : [];
}
