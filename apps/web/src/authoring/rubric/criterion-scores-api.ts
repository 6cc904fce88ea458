// The rubric editor's one call: what named settings earn on each criterion of the question as drafted
// (apps/api routes/authoring-criteria.ts). The reply is parsed with the shared schema; a refusal is an HttpError.
import { CriterionScoresSchema, type CriterionScores, type CriterionScoresRequest } from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

export const fetchCriterionScores = (request: CriterionScoresRequest, signal?: AbortSignal): Promise<CriterionScores> =>
  callJson(CriterionScoresSchema, "POST", "/api/authoring/criterion-scores", request, signal);
