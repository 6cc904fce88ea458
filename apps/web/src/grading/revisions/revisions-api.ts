// The saved versions of one answer (apps/api routes/dashboard-requests.ts), parsed with the shared schema.
import { AnswerRevisionListSchema, type AnswerRevisionList } from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

export const fetchRevisions = (
  attemptId: string,
  questionId: string,
  signal?: AbortSignal,
): Promise<AnswerRevisionList> =>
  callJson(
    AnswerRevisionListSchema,
    "GET",
    `/api/attempts/${enc(attemptId)}/questions/${enc(questionId)}/revisions`,
    undefined,
    signal,
  );
