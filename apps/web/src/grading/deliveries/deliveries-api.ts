// The grade-delivery panel's calls (apps/api routes/lti-api.ts), parsed with the shared schemas.
import { GradeDeliveryListSchema, GradeDeliveryRetrySchema } from "@volumevisual/quiz-schema";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

export const fetchGradeDeliveries = (placementId: string, signal?: AbortSignal) =>
  callJson(GradeDeliveryListSchema, "GET", `/api/placements/${enc(placementId)}/grade-deliveries`, undefined, signal);

export const retryGradeDeliveries = (placementId: string) =>
  callJson(GradeDeliveryRetrySchema, "POST", `/api/placements/${enc(placementId)}/grade-deliveries/retry`);
