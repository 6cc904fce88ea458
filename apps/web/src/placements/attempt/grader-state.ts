// What staff are told about one question's score: the automatic grader's state (waiting, failed, left a criterion
// for a person, done) and the short score line in the question's heading. Status values: ScoreStatusSchema and
// GradingJobViewSchema in packages/quiz-schema/src/api/grading.ts.
import type { QuestionScore } from "@volumevisual/quiz-schema";
import { formatPoints as points } from "../../lib/format/numbers.ts";
import { failureText, failureWords, retryAdvice, triesText } from "../grading/failure-words.ts";

export type GraderState =
  | { kind: "waiting"; text: string; detail: string }
  | { kind: "failed"; text: string; detail: string; jobId: string }
  | { kind: "needs-review"; text: string; detail: string }
  | { kind: "graded"; text: string; detail: string }
  | { kind: "person"; text: string; detail: string };

/** "A", "A and B", "A, B and C". */
export function joinWords(words: readonly string[]): string {
  if (words.length <= 1) return words[0] ?? "";
  return `${words.slice(0, -1).join(", ")} and ${words[words.length - 1]}`;
}

/**
 * Who gave a final score, in words: "by Ada" for a person (named by the API, quiz/score-views.ts), "by the grader"
 * for the automatic grader, "at submit" for choice scoring; "by a person" only for a person's score whose author
 * the server no longer knows.
 */
export function scoredBy(score: Pick<QuestionScore, "source" | "gradedBy">): string {
  switch (score.source) {
    case "staff":
      return score.gradedBy?.displayName ? `by ${score.gradedBy.displayName}` : "by a person";
    case "grader":
      return "by the grader";
    case "auto":
      return "at submit";
    case null:
      return "";
  }
}

/** Whether the grader is still at work on this answer (the attempt's view is then refreshed). */
export const graderBusy = (score: QuestionScore | undefined): boolean =>
  score?.job?.state === "queued" || score?.job?.state === "running";

/** The grader's state for a question it grades; null for questions it does not (no job, no grader score). */
export function graderState(score: QuestionScore | undefined): GraderState | null {
  if (!score) return null;
  const job = score.job;
  if (score.source === "staff" && score.status === "graded") {
    const by = scoredBy(score);
    return {
      kind: "person",
      text: `Scored ${by}`,
      detail: job ? "A person's score stands over the automatic grader's." : "",
    };
  }
  if (job && (job.state === "queued" || job.state === "running")) {
    const retrying =
      job.state === "queued" && job.tries > 0 && job.reason !== null
        ? `The last try failed (${failureWords(job.reason)}); ${triesText(job)} used.`
        : "";
    return {
      kind: "waiting",
      text: "Waiting for the grader",
      detail: job.state === "running" ? "Being graded now." : retrying || "In the queue.",
    };
  }
  if (job?.state === "failed")
    return {
      kind: "failed",
      text: failureText(job),
      detail: `${triesText(job)}. ${retryAdvice(job.reason)}`,
      jobId: job.id,
    };
  if (score.status === "needs_review") {
    const waiting = score.criteria.filter((c) => c.pending).map((c) => c.label);
    const text =
      waiting.length === 0
        ? "Needs review: a criterion is judged by a person"
        : `Needs review: ${joinWords(waiting)} ${waiting.length === 1 ? "is" : "are"} judged by a person`;
    return { kind: "needs-review", text, detail: "Score it below; the grader's points for the rest are filled in." };
  }
  if (score.status === "graded" && score.source === "grader")
    return { kind: "graded", text: "Graded by the automatic grader", detail: "" };
  return null;
}

/** The score line in a question's heading. */
export function scoreSummary(score: QuestionScore | undefined): string {
  if (!score) return "—";
  const of = score.points === null ? null : `${points(score.points)} / ${points(score.maxPoints)}`;
  switch (score.status) {
    case "graded": {
      const by = scoredBy(score);
      return `${of ?? "—"}${by ? ` (${by})` : ""}`;
    }
    case "needs_review":
      return `${of ?? "—"} so far, needs review`;
    case "pending":
      if (score.job?.state === "failed") return "Grading failed";
      return graderBusy(score) ? "Waiting for the grader" : "Waiting for grading";
  }
}
