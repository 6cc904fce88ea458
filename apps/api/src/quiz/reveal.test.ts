// The answer key is shown only when no attempt of the student can still use it: by policy, attempts left, the due
// date, and never while an attempt runs.
import { describe, expect, it } from "vitest";
import { answersRevealed } from "./reveal.ts";

const now = new Date("2027-03-01T12:00:00Z");
const past = "2027-03-01T11:00:00.000Z";
const future = "2027-03-02T11:00:00.000Z";
const submitted = { status: "submitted" as const };
const running = { status: "in_progress" as const };
type Status = { status: "in_progress" | "submitted" };
const student = (n: number, extraAttempts = 0, last: Status = submitted) => ({
  attempts: [...Array.from({ length: n - 1 }, () => submitted), ...(n > 0 ? [last] : [])],
  extraAttempts,
});

describe("answersRevealed", () => {
  it("never under `never`", () => {
    expect(answersRevealed({ revealAnswers: "never", attemptsAllowed: 1, dueAt: past }, student(1), now)).toBe(false);
  });

  it("after the due date: not while attempts remain before it, and at once after it", () => {
    const s = { revealAnswers: "after_due_date" as const, attemptsAllowed: 2 };
    expect(answersRevealed({ ...s, dueAt: future }, student(1), now)).toBe(false);
    expect(answersRevealed({ ...s, dueAt: future }, student(2), now)).toBe(false); // others are still working
    expect(answersRevealed({ ...s, dueAt: past }, student(1), now)).toBe(true);
  });

  it("after the due date, with no due date: after the last attempt", () => {
    const s = { revealAnswers: "after_due_date" as const, attemptsAllowed: 2, dueAt: null };
    expect(answersRevealed(s, student(1), now)).toBe(false);
    expect(answersRevealed(s, student(2), now)).toBe(true);
    expect(answersRevealed(s, student(2, 1), now)).toBe(false); // an extra attempt is an attempt left
    expect(answersRevealed({ ...s, attemptsAllowed: null }, student(5), now)).toBe(false);
  });

  it("after the last attempt: once none is left or none can start", () => {
    const s = { revealAnswers: "after_last_attempt" as const, attemptsAllowed: 2 };
    expect(answersRevealed({ ...s, dueAt: future }, student(1), now)).toBe(false);
    expect(answersRevealed({ ...s, dueAt: future }, student(2), now)).toBe(true);
    expect(answersRevealed({ ...s, dueAt: past }, student(1), now)).toBe(true);
    expect(answersRevealed({ ...s, attemptsAllowed: null, dueAt: null }, student(3), now)).toBe(false);
  });

  it("never while one of the student's attempts runs", () => {
    const s = { revealAnswers: "after_last_attempt" as const, attemptsAllowed: 2, dueAt: past };
    expect(answersRevealed(s, student(2, 0, running), now)).toBe(false);
  });
});
