// Regrade requests in words, the same for the student's results page and staff's queue.
import type { RegradeRequest, RegradeRequestStatus } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";

export const STATUS_WORDS: Record<RegradeRequestStatus, { student: string; staff: string }> = {
  open: { student: "Waiting for an answer from the course staff", staff: "Open" },
  escalated: { student: "Passed to your instructor, waiting for an answer", staff: "Escalated to the instructor" },
  resolved: { student: "Answered", staff: "Resolved" },
};

/** "Score changed from 40 to 55 points", "Score unchanged (40 points)", or "" before the answer. */
export function outcomeWords(r: Pick<RegradeRequest, "status" | "oldPoints" | "newPoints">): string {
  if (r.status !== "resolved") return "";
  if (r.newPoints === null) return "";
  if (r.oldPoints === null || r.oldPoints !== r.newPoints)
    return r.oldPoints === null
      ? `Score set to ${formatPoints(r.newPoints)} points`
      : `Score changed from ${formatPoints(r.oldPoints)} to ${formatPoints(r.newPoints)} points`;
  return `Score unchanged (${formatPoints(r.newPoints)} points)`;
}

/** Characters left of a message, said when few are left ("12 characters left"), else "". */
export function charactersLeft(text: string, max: number): string {
  const left = max - text.trim().length;
  if (left < 0) return `${-left} characters too many`;
  return left <= 200 ? `${left} characters left` : "";
}
