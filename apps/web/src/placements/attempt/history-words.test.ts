import { describe, expect, it } from "vitest";
import { changeActor, changeText } from "./history-words.ts";

describe("score history in words", () => {
  it("names who or what changed a score", () => {
    expect(changeActor({ source: "grader", by: null, regradeId: null })).toBe("Automatic grader");
    expect(changeActor({ source: "auto", by: null, regradeId: null })).toBe("At submit");
    expect(
      changeActor({
        source: "staff",
        by: { id: "00000000-0000-4000-8000-0000000000bb", displayName: "Ada" },
        regradeId: null,
      }),
    ).toBe("Ada");
    expect(changeActor({ source: "grader", by: null, regradeId: "00000000-0000-4000-8000-0000000000cc" })).toBe(
      "Automatic grader (regrade)",
    );
  });

  it("shows old and new points with their status", () => {
    expect(changeText({ oldStatus: null, newStatus: "pending", oldPoints: null, newPoints: null })).toBe("— → waiting");
    expect(changeText({ oldStatus: "pending", newStatus: "needs_review", oldPoints: null, newPoints: 20 })).toBe(
      "waiting → 20 (needs review)",
    );
    expect(changeText({ oldStatus: "needs_review", newStatus: "graded", oldPoints: 20, newPoints: 27.5 })).toBe(
      "20 (needs review) → 27.5 (graded)",
    );
  });
});
