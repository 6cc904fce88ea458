// When a student's released results may show the answer key (correct options, explanations): the placement's
// `revealAnswers` (RevealAnswersSchema in quiz-schema), and never while the key could still help the student, or a
// classmate they pass it to, with an attempt: releasing the scores of attempt 1 must not hand over the key to
// attempt 2.
import type { EffectiveSettings } from "@volumevisual/quiz-schema";

export interface StudentAttempts {
  /** The student's attempts at the placement, every status. */
  attempts: readonly { status: "in_progress" | "submitted" }[];
  /** Their accommodation's extra attempts. */
  extraAttempts: number;
}

/** Whether the answer key may be shown to this student now. */
export function answersRevealed(
  settings: Pick<EffectiveSettings, "revealAnswers" | "attemptsAllowed" | "dueAt">,
  student: StudentAttempts,
  now: Date,
): boolean {
  if (settings.revealAnswers === "never") return false;
  if (student.attempts.some((a) => a.status === "in_progress")) return false;
  const pastDue = settings.dueAt !== null && new Date(settings.dueAt).getTime() <= now.getTime();
  const allowed = settings.attemptsAllowed === null ? null : settings.attemptsAllowed + student.extraAttempts;
  const noneLeft = allowed !== null && student.attempts.length >= allowed;
  if (settings.revealAnswers === "after_due_date") return settings.dueAt !== null ? pastDue : noneLeft;
  // after_last_attempt: no other attempt can be started, because all are used or because the quiz is past due.
  return noneLeft || pastDue;
}
