// The question grading page's calls to the API (apps/api routes/dashboard-questions.ts, and the staff score of
// routes/attempts.ts). Every reply is parsed with the shared schemas; errors become HttpError with the server's
// code and message.
import {
  GradingAnswerSchema,
  GroupScoreResultSchema,
  QuestionQueueSchema,
  QuestionScoreSchema,
  type ScoreInput,
} from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

const base = (placementId: string, questionId: string) =>
  `/api/placements/${enc(placementId)}/questions/${enc(questionId)}`;

export const fetchQueue = (placementId: string, questionId: string) =>
  callJson(QuestionQueueSchema, "GET", `${base(placementId, questionId)}/queue`);

export const fetchAnswer = (placementId: string, questionId: string, attemptId: string) =>
  callJson(GradingAnswerSchema, "GET", `${base(placementId, questionId)}/answers/${enc(attemptId)}`);

export const acceptAnswer = (placementId: string, questionId: string, attemptId: string) =>
  callJson(GradingAnswerSchema, "POST", `${base(placementId, questionId)}/answers/${enc(attemptId)}/accept`);

export const scoreGroup = (placementId: string, questionId: string, attemptIds: string[], score: ScoreInput) =>
  callJson(GroupScoreResultSchema, "POST", `${base(placementId, questionId)}/group-score`, { attemptIds, score });

export const scoreAnswer = (attemptId: string, questionId: string, score: ScoreInput) =>
  callJson(QuestionScoreSchema, "PUT", `/api/attempts/${enc(attemptId)}/scores/${enc(questionId)}`, score);
