// A regrade and its preview in words (RegradeSchema and RegradeListSchema, packages/quiz-schema/src/api/grading.ts).
import type { Regrade, RegradeItem } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";
import { failureWords } from "../grading/failure-words.ts";

const answers = (n: number) => `${n} ${n === 1 ? "answer" : "answers"}`;

/** "The rubric of Q6 changed in the quiz file since 12 answers were graded." */
export function rubricChangedText(question: string, attempts: number): string {
  return `The rubric of ${question} changed in the quiz file since ${answers(attempts)} ${attempts === 1 ? "was" : "were"} graded.`;
}

/** "3 of 40 answers change; 2 keep a person's score; 5 still being graded; 1 failed." */
export function regradeCountsText(r: Pick<Regrade, "state" | "counts">): string {
  const c = r.counts;
  const verb = r.state === "applied" ? "changed" : c.changes === 1 ? "changes" : "change";
  const parts = [`${c.changes} of ${answers(c.total)} ${verb}`];
  if (c.kept > 0) parts.push(`${c.kept} ${c.kept === 1 ? "keeps" : "keep"} a person's score`);
  const waiting = c.total - c.ready - c.failed;
  if (waiting > 0 && r.state === "preparing") parts.push(`${waiting} still being graded`);
  if (c.failed > 0) parts.push(`${c.failed} failed`);
  return `${parts.join("; ")}.`;
}

export function regradeStateWords(state: Regrade["state"]): string {
  switch (state) {
    case "preparing":
      return "Preparing the preview";
    case "ready":
      return "Ready to apply";
    case "applied":
      return "Applied";
    case "cancelled":
      return "Cancelled";
  }
}

/** "20 → 25", "20 → …" while the grader is at it, "— → 0" for an unscored answer. */
export function itemChangeText(i: Pick<RegradeItem, "oldPoints" | "newPoints" | "state">): string {
  const side = (n: number | null) => (n === null ? "—" : formatPoints(n));
  const next = i.state === "pending" ? "…" : i.state === "failed" ? "?" : side(i.newPoints);
  return `${side(i.oldPoints)} → ${next}`;
}

/** A failed item's reason in words, with what went wrong. */
export function itemFailureText(failure: RegradeItem["failure"]): string {
  if (!failure) return "failed";
  return `failed: ${failureWords(failure.reason)}${failure.detail ? ` — ${failure.detail}` : ""}`;
}

/** What happens to this answer: kept, pending, failed (with why), left for a person, changes, or stays. */
export function itemNote(i: Pick<RegradeItem, "state" | "kept" | "changes" | "failure" | "newStatus">): string {
  if (i.state === "pending") return "pending";
  if (i.state === "failed") return itemFailureText(i.failure);
  if (i.kept) return "kept: scored by a person";
  if (i.newStatus === "needs_review") return "needs review by a person";
  return i.changes ? "changes" : "no change";
}

/** Whether Apply can be pressed: only a ready preview that is not applied or cancelled. */
export const canApply = (r: Pick<Regrade, "state">) => r.state === "ready";
export const canCancel = (r: Pick<Regrade, "state">) => r.state === "preparing" || r.state === "ready";
