// The versions page's calls to the API (apps/api routes/authoring-quizzes.ts): the published versions of a course
// quiz, one version's content, and the draft (to compare with the newest version). Replies are parsed with the
// shared schemas of packages/quiz-schema/src/api/authoring.ts.
import { CourseQuizDraftSchema, QuizVersionContentSchema, QuizVersionListSchema } from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

const base = (quizId: string) => `/api/authoring/quizzes/${encodeURIComponent(quizId)}`;

export const fetchVersions = (quizId: string, signal?: AbortSignal) =>
  callJson(QuizVersionListSchema, "GET", `${base(quizId)}/versions`, undefined, signal);

export const fetchVersion = (quizId: string, number: number, signal?: AbortSignal) =>
  callJson(QuizVersionContentSchema, "GET", `${base(quizId)}/versions/${number}`, undefined, signal);

export const fetchDraft = (quizId: string, signal?: AbortSignal) =>
  callJson(CourseQuizDraftSchema, "GET", base(quizId), undefined, signal);
