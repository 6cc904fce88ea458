// Why the automatic grader could not grade an answer, in words for staff (GradingFailureReasonSchema in
// packages/quiz-schema/src/api/grading.ts lists the reasons and which of them another try can cure).
import type { GradingFailureReason, GradingJobView } from "@volumevisual/quiz-schema";

const WORDS: Record<GradingFailureReason, string> = {
  timeout: "the rendering took too long",
  "webgl-unavailable": "the grading worker's browser has no WebGL2",
  "shader-compile": "a shader did not compile",
  "dataset-missing": "the data set is not installed on the server",
  "invalid-submission": "the submitted parameters are not valid",
  "render-failed": "the rendering failed",
  "worker-lost": "the grading worker stopped during the job too often",
  internal: "an error inside the grader",
};

/** Failures that come out the same on every try until someone changes the server or the answer. */
const STUBBORN: ReadonlySet<GradingFailureReason> = new Set([
  "shader-compile",
  "dataset-missing",
  "invalid-submission",
]);

export function failureWords(reason: GradingFailureReason | null): string {
  return reason === null ? "for a reason the grader did not record" : WORDS[reason];
}

/** "Grading failed: the rendering took too long — Timed out after 60 s". */
export function failureText(job: Pick<GradingJobView, "reason" | "detail">): string {
  const detail = job.detail?.trim();
  return `Grading failed: ${failureWords(job.reason)}${detail ? ` — ${detail}` : ""}`;
}

/** What a retry can do, said beside the Retry button. */
export function retryAdvice(reason: GradingFailureReason | null): string {
  if (reason !== null && STUBBORN.has(reason))
    return "Another try gives the same result until the cause is fixed; you can also score the answer by hand.";
  return "The grader gave up after its tries; another try may work.";
}

export function triesText(job: Pick<GradingJobView, "tries" | "maxTries">): string {
  return `${job.tries} of ${job.maxTries} ${job.maxTries === 1 ? "try" : "tries"}`;
}
