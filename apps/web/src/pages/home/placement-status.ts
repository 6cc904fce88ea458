// Where a student stands with one placed quiz, in words, for their home page: running, not started, submitted (with
// the released score), out of attempts, or closed by its due date; and what the link to it does.
import type { Placement } from "@volumevisual/quiz-schema";

export interface StudentStatus {
  /** "Not started", "In progress", "Submitted: 7 of 10 points", … */
  text: string;
  /** The link's words: what opening the quiz does now. */
  action: "Start" | "Continue" | "Open" | "See results";
  /** Whether the quiz wants something from the student (a running attempt, or one they can still start). */
  open: boolean;
}

const points = (n: number) => `${Math.round(n * 100) / 100}`;

export function studentStatus(p: Placement, now: Date): StudentStatus {
  const attempts = p.me?.attempts ?? [];
  const running = attempts.find((a) => a.status === "in_progress");
  if (running) return { text: "In progress", action: "Continue", open: true };

  const closed = p.settings.dueAt !== null && now.getTime() >= new Date(p.settings.dueAt).getTime();
  const last = attempts.at(-1);
  const result = !last
    ? null
    : last.releasedAt !== null && last.score !== null
      ? `Submitted: ${points(last.score)} of ${points(last.maxScore)} points`
      : "Submitted; the score is not released yet";

  if (closed)
    return {
      text: result ? `Closed · ${result}` : "Closed: the due date has passed",
      action: result ? "See results" : "Open",
      open: false,
    };
  if (!last) return { text: "Not started", action: "Start", open: true };
  if (p.me?.attemptsLeft === 0) return { text: result!, action: "See results", open: false };
  return { text: result!, action: "Open", open: true };
}
