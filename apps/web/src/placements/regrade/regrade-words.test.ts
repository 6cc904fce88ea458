import { describe, expect, it } from "vitest";
import {
  canApply,
  canCancel,
  itemChangeText,
  itemNote,
  regradeCountsText,
  rubricChangedText,
} from "./regrade-words.ts";

const counts = (patch: Partial<Record<"total" | "ready" | "failed" | "changes" | "kept", number>>) => ({
  total: 40,
  ready: 40,
  failed: 0,
  changes: 3,
  kept: 2,
  ...patch,
});

describe("regrades in words", () => {
  it("says which question's rubric changed and for how many answers", () => {
    expect(rubricChangedText("Q6", 12)).toBe("The rubric of Q6 changed in the quiz file since 12 answers were graded.");
    expect(rubricChangedText("Q6", 1)).toBe("The rubric of Q6 changed in the quiz file since 1 answer was graded.");
  });

  it("counts what a preview changes", () => {
    expect(regradeCountsText({ state: "ready", counts: counts({}) })).toBe(
      "3 of 40 answers change; 2 keep a person's score.",
    );
    expect(regradeCountsText({ state: "preparing", counts: counts({ ready: 30, failed: 1, kept: 0 }) })).toBe(
      "3 of 40 answers change; 9 still being graded; 1 failed.",
    );
    expect(regradeCountsText({ state: "applied", counts: counts({ changes: 1, kept: 1 }) })).toBe(
      "1 of 40 answers changed; 1 keeps a person's score.",
    );
  });

  it("describes each answer of the preview", () => {
    expect(itemChangeText({ oldPoints: 20, newPoints: 25, state: "ready" })).toBe("20 → 25");
    expect(itemChangeText({ oldPoints: null, newPoints: null, state: "pending" })).toBe("— → …");
    const item = { state: "ready", kept: false, changes: false, failure: null, newStatus: "graded" } as const;
    expect(itemNote({ ...item, kept: true })).toBe("kept: scored by a person");
    expect(itemNote({ ...item, state: "pending", newStatus: null })).toBe("pending");
    expect(itemNote({ ...item, state: "failed", failure: { reason: "timeout", detail: "No image after 60 s." } })).toBe(
      "failed: the rendering took too long — No image after 60 s.",
    );
    expect(itemNote({ ...item, state: "failed", failure: { reason: "internal", detail: "" } })).toMatch(/^failed: /);
    expect(itemNote({ ...item, state: "failed" })).toBe("failed");
    expect(itemNote({ ...item, changes: true })).toBe("changes");
    expect(itemNote(item)).toBe("no change");
    expect(itemNote({ ...item, newStatus: "needs_review" })).toBe("needs review by a person");
  });

  it("applies only a ready preview and cancels only an open one", () => {
    expect(canApply({ state: "ready" })).toBe(true);
    expect(canApply({ state: "preparing" })).toBe(false);
    expect(canCancel({ state: "preparing" })).toBe(true);
    expect(canCancel({ state: "applied" })).toBe(false);
  });
});
