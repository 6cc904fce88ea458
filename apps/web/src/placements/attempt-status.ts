// An attempt's state in the attempts list, in words: its `gradingState` says whether every question has its final
// score, and its question counts (QuestionCountsSchema, packages/quiz-schema/src/api/grading.ts) say what waits:
// the grader, a person's review, or a grading that failed.
import type { StaffAttempt } from "@volumevisual/quiz-schema";

export function statusText(a: Pick<StaffAttempt, "status" | "submitReason">): string {
  if (a.status === "in_progress") return "Running";
  const how =
    a.submitReason === "deadline" ? " (time ran out)" : a.submitReason === "staff" ? " (closed by staff)" : "";
  return `Submitted${how}`;
}

const answers = (n: number) => `${n} ${n === 1 ? "answer" : "answers"}`;

/** Where grading stands: released, graded, or what still waits (the grader, a person, a failed grading). */
export function gradingText(a: Pick<StaffAttempt, "status" | "releasedAt" | "gradingState" | "questions">): string {
  if (a.status === "in_progress") return "—";
  if (a.releasedAt) return "Released";
  if (a.gradingState === "graded") return "Graded, not released";
  const { pending, needsReview, gradingFailed } = a.questions;
  const parts = [
    gradingFailed > 0 ? `grading failed for ${answers(gradingFailed)}` : null,
    needsReview > 0 ? `${answers(needsReview)} ${needsReview === 1 ? "needs" : "need"} review` : null,
    pending - gradingFailed > 0 ? `${answers(pending - gradingFailed)} waiting for grading` : null,
  ].filter((p): p is string => p !== null);
  if (parts.length === 0) return "Waiting for grading";
  const text = parts.join("; ");
  return text[0]!.toUpperCase() + text.slice(1);
}
