// A student's grade delivery as the panel names it: `delivered` (the LMS has this grade), `unchanged` (the LMS
// already had it, so it was not sent again), `pending` (not tried yet), `failed` (the LMS refused or could not be
// reached; another try is due), `not_sent` (the course has no LMS). From the reply of
// GET /api/placements/:id/grade-deliveries (apps/api lti/deliveries.ts).
import type { GradeDeliveryStudent } from "@volumevisual/quiz-schema";

export type DeliveryState = "delivered" | "unchanged" | "pending" | "failed" | "not_sent";

export function deliveryState(s: Pick<GradeDeliveryStudent, "state" | "history">): DeliveryState {
  if (s.state === "no_lms") return "not_sent";
  if (s.state === "retrying") return "failed";
  if (s.state === "waiting") return "pending";
  // History is newest first: the try that ended the newest grade says whether it went out or was already there.
  return s.history[0]?.outcome === "unchanged" ? "unchanged" : "delivered";
}

export const DELIVERY_WORDS: Record<DeliveryState, string> = {
  delivered: "Delivered",
  unchanged: "Unchanged (the LMS had it)",
  pending: "Pending",
  failed: "Failed, will retry",
  not_sent: "Not sent (no LMS)",
};
