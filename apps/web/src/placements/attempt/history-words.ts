// One row of a question's score history (ScoreChangeSchema, packages/quiz-schema/src/api/grading.ts) in words:
// who or what changed the score, and from what to what.
import type { ScoreChange, ScoreStatus } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";

const STATUS: Record<ScoreStatus, string> = {
  pending: "waiting",
  needs_review: "needs review",
  graded: "graded",
};

const pts = (n: number | null) => (n === null ? "no points" : formatPoints(n));

/** "Ada", "Automatic grader", "Scored at submit", each with "(regrade)" when a regrade made the change. */
export function changeActor(c: Pick<ScoreChange, "source" | "by" | "regradeId">): string {
  const who =
    c.source === "staff" ? (c.by?.displayName ?? "Staff") : c.source === "grader" ? "Automatic grader" : "At submit";
  return c.regradeId ? `${who} (regrade)` : who;
}

/** "— → 20 (needs review)", "20 (needs review) → 25 (graded)"; the status is named only where it says something. */
export function changeText(c: Pick<ScoreChange, "oldStatus" | "newStatus" | "oldPoints" | "newPoints">): string {
  const side = (status: ScoreStatus | null, points: number | null) => {
    if (status === null) return "—";
    if (status === "pending" && points === null) return STATUS.pending;
    return `${pts(points)} (${STATUS[status]})`;
  };
  return `${side(c.oldStatus, c.oldPoints)} → ${side(c.newStatus, c.newPoints)}`;
}
