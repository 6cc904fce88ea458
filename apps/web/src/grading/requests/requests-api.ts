// Regrade requests on the API (apps/api routes/dashboard-requests.ts): a student's own (ask, read back) and
// staff's queue (read, resolve, escalate). Every reply is parsed with the shared schemas; errors become HttpError
// with the server's code and message.
import {
  EscalateRegradeRequestSchema,
  NewRegradeRequestSchema,
  RegradeRequestListSchema,
  RegradeRequestQueueSchema,
  RegradeRequestSchema,
  ResolveRegradeRequestSchema,
  StaffRegradeRequestSchema,
} from "@volumevisual/quiz-schema";
import type { z } from "zod";
import { callJson } from "../../lib/http/call-json.ts";

const enc = encodeURIComponent;

export const fetchMyRegradeRequests = (attemptId: string, signal?: AbortSignal) =>
  callJson(RegradeRequestListSchema, "GET", `/api/attempts/${enc(attemptId)}/regrade-requests`, undefined, signal);

export const askForRegrade = (attemptId: string, request: z.input<typeof NewRegradeRequestSchema>) =>
  callJson(
    RegradeRequestSchema,
    "POST",
    `/api/attempts/${enc(attemptId)}/regrade-requests`,
    NewRegradeRequestSchema.parse(request),
  );

export const fetchRegradeQueue = (placementId: string, signal?: AbortSignal) =>
  callJson(RegradeRequestQueueSchema, "GET", `/api/placements/${enc(placementId)}/regrade-requests`, undefined, signal);

export const resolveRegradeRequest = (requestId: string, body: z.input<typeof ResolveRegradeRequestSchema>) =>
  callJson(
    StaffRegradeRequestSchema,
    "POST",
    `/api/regrade-requests/${enc(requestId)}/resolve`,
    ResolveRegradeRequestSchema.parse(body),
  );

export const escalateRegradeRequest = (requestId: string, body: z.input<typeof EscalateRegradeRequestSchema>) =>
  callJson(
    StaffRegradeRequestSchema,
    "POST",
    `/api/regrade-requests/${enc(requestId)}/escalate`,
    EscalateRegradeRequestSchema.parse(body),
  );
