import { describe, expect, it } from "vitest";
import { gradingText, statusText } from "./attempt-status.ts";

describe("an attempt's state in the attempts list", () => {
  const counts = { pending: 0, needsReview: 0, gradingFailed: 0 };
  const submitted = { status: "submitted", releasedAt: null, gradingState: "pending", questions: counts } as const;
  const waiting = (q: Partial<typeof counts>) => ({ ...submitted, questions: { ...counts, ...q } });

  it("says how the attempt was closed", () => {
    expect(statusText({ status: "in_progress", submitReason: null })).toBe("Running");
    expect(statusText({ status: "submitted", submitReason: "deadline" })).toBe("Submitted (time ran out)");
    expect(statusText({ status: "submitted", submitReason: "student" })).toBe("Submitted");
  });

  it("tells waiting, failed, graded and released apart", () => {
    expect(gradingText({ ...submitted, status: "in_progress", gradingState: "not_submitted" })).toBe("—");
    expect(gradingText(waiting({ pending: 7 }))).toBe("7 answers waiting for grading");
    expect(gradingText(waiting({ pending: 2, gradingFailed: 2 }))).toBe("Grading failed for 2 answers");
    expect(gradingText(waiting({ pending: 3, gradingFailed: 1, needsReview: 1 }))).toBe(
      "Grading failed for 1 answer; 1 answer needs review; 2 answers waiting for grading",
    );
    expect(gradingText(waiting({ needsReview: 2 }))).toBe("2 answers need review");
    expect(gradingText({ ...submitted, gradingState: "graded" })).toBe("Graded, not released");
    expect(gradingText({ ...submitted, gradingState: "graded", releasedAt: "2026-03-02T10:00:00.000Z" })).toBe(
      "Released",
    );
  });
});
