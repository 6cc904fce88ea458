import type { AttemptSummary, Placement } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { studentStatus } from "./placement-status.ts";

const NOW = new Date("2027-03-01T12:00:00Z");
const ID = "7f4c2d2e-9b1a-4c1e-8f00-1d2e3f4a5b6c";

function attempt(over: Partial<AttemptSummary> = {}): AttemptSummary {
  return {
    id: ID,
    placementId: ID,
    number: 1,
    status: "submitted",
    startedAt: "2027-02-01T10:00:00Z",
    deadlineAt: null,
    submittedAt: "2027-02-01T10:30:00Z",
    submitReason: "student",
    gradingState: "graded",
    releasedAt: null,
    score: null,
    maxScore: 10,
    ...over,
  };
}

function placement(attempts: AttemptSummary[], over: { dueAt?: string | null; attemptsLeft?: number | null } = {}) {
  return {
    id: ID,
    title: "Week 3",
    quiz: { id: "q", title: "Q", description: "", questionCount: 3, maxScore: 10 },
    settings: {
      attemptsAllowed: 2,
      timeLimitMinutes: null,
      dueAt: over.dueAt ?? null,
      releasePolicy: "hold",
      revealAnswers: "after_due_date",
      anonymousGrading: false,
    },
    me: { extraTimeMinutes: 0, extraAttempts: 0, attemptsLeft: over.attemptsLeft ?? 2, attempts },
  } satisfies Placement;
}

describe("studentStatus", () => {
  it("says not started, and Start", () => {
    expect(studentStatus(placement([]), NOW)).toEqual({ text: "Not started", action: "Start", open: true });
  });

  it("says a running attempt is in progress, even past the due date", () => {
    const p = placement([attempt({ status: "in_progress", submittedAt: null })], { dueAt: "2027-02-01T00:00:00Z" });
    expect(studentStatus(p, NOW)).toEqual({ text: "In progress", action: "Continue", open: true });
  });

  it("shows a released score, and no score before release", () => {
    const released = attempt({ releasedAt: "2027-02-02T00:00:00Z", score: 7.5 });
    expect(studentStatus(placement([released], { attemptsLeft: 1 }), NOW)).toEqual({
      text: "Submitted: 7.5 of 10 points",
      action: "Open",
      open: true,
    });
    // A score without a release (staff's view of the same attempt) is not shown as the student's result.
    expect(studentStatus(placement([attempt({ score: 6 })], { attemptsLeft: 1 }), NOW).text).toBe(
      "Submitted; the score is not released yet",
    );
    expect(studentStatus(placement([attempt()], { attemptsLeft: 0 }), NOW)).toEqual({
      text: "Submitted; the score is not released yet",
      action: "See results",
      open: false,
    });
  });

  it("says closed once the due date has passed", () => {
    expect(studentStatus(placement([], { dueAt: "2027-03-01T12:00:00Z" }), NOW)).toEqual({
      text: "Closed: the due date has passed",
      action: "Open",
      open: false,
    });
    expect(studentStatus(placement([attempt()], { dueAt: "2027-02-15T00:00:00Z" }), NOW)).toEqual({
      text: "Closed · Submitted; the score is not released yet",
      action: "See results",
      open: false,
    });
    // One minute before the due date it is still open.
    expect(studentStatus(placement([], { dueAt: "2027-03-01T12:01:00Z" }), NOW).open).toBe(true);
  });
});
