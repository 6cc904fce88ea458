// The placement survey on the API (apps/api routes/survey.ts): a student's view and response, and staff's catalogue
// and attach settings. Every reply is parsed with the shared schemas; errors become HttpError with the server's
// code and message.
import {
  PlacementSurveyInputSchema,
  PlacementSurveySchema,
  SurveyCatalogueSchema,
  SurveyResponseInputSchema,
  SurveyViewSchema,
  type SurveyAnswers,
} from "@volumevisual/quiz-schema";
import type { z } from "zod";
import { callJson } from "../lib/http/call-json.ts";

const enc = encodeURIComponent;
const base = (placementId: string) => `/api/placements/${enc(placementId)}/survey`;

export const fetchSurveyView = (placementId: string, signal?: AbortSignal) =>
  callJson(SurveyViewSchema, "GET", base(placementId), undefined, signal);

export const sendSurveyResponse = (placementId: string, answers: SurveyAnswers) =>
  callJson(SurveyViewSchema, "PUT", `${base(placementId)}/response`, SurveyResponseInputSchema.parse({ answers }));

export const fetchSurveyCatalogue = (signal?: AbortSignal) =>
  callJson(SurveyCatalogueSchema, "GET", "/api/surveys", undefined, signal);

export const fetchSurveySettings = (placementId: string, signal?: AbortSignal) =>
  callJson(PlacementSurveySchema.nullable(), "GET", `${base(placementId)}/settings`, undefined, signal);

export const putSurveySettings = (placementId: string, input: z.input<typeof PlacementSurveyInputSchema>) =>
  callJson(PlacementSurveySchema, "PUT", `${base(placementId)}/settings`, PlacementSurveyInputSchema.parse(input));

/** Removes the survey; `withResponses` confirms deleting the responses it has (the server refuses otherwise). */
export const deleteSurveySettings = (placementId: string, withResponses: boolean) =>
  callJson(
    PlacementSurveySchema.nullable(),
    "DELETE",
    `${base(placementId)}/settings${withResponses ? "?confirm=1" : ""}`,
  );
