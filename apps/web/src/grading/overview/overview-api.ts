// The grading overview's calls to the API (apps/api routes/dashboard-overview.ts, and the whole placement's release
// in routes/placements.ts). Replies are parsed with the shared schemas; a reply that is not ok becomes an HttpError
// with the server's message.
import {
  GradingOverviewSchema,
  QuestionReleaseResultSchema,
  ReleaseReplySchema,
  TaReleaseSettingSchema,
} from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

export type NamesChoice = "show" | "hide";

export const fetchGradingOverview = (placementId: string, names: NamesChoice, signal?: AbortSignal) =>
  callJson(
    GradingOverviewSchema,
    "GET",
    `/api/placements/${enc(placementId)}/grading-overview${names === "hide" ? "?names=hide" : ""}`,
    undefined,
    signal,
  );

export const releaseQuestion = (placementId: string, questionId: string) =>
  callJson(
    QuestionReleaseResultSchema,
    "POST",
    `/api/placements/${enc(placementId)}/questions/${enc(questionId)}/release`,
  );

export const releaseWholePlacement = (placementId: string) =>
  callJson(ReleaseReplySchema, "POST", `/api/placements/${enc(placementId)}/release`, {});

export const setTaCanRelease = (taCanRelease: boolean) =>
  callJson(TaReleaseSettingSchema, "PUT", "/api/course/ta-release", { taCanRelease });

export const exportUrl = (placementId: string, which: "scores" | "gradebook", names: NamesChoice) =>
  `/api/placements/${enc(placementId)}/exports/${which}.csv${which === "scores" && names === "hide" ? "?names=hide" : ""}`;

/** The question-by-question grading page (apps/web grading/question), optionally at one attempt. */
export const questionGradingPath = (placementId: string, questionId: string, attemptId?: string) =>
  `/placements/${enc(placementId)}/grading/${enc(questionId)}${attemptId ? `?attempt=${enc(attemptId)}` : ""}`;
