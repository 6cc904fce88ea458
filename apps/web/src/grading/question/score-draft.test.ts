import type { CriterionResult } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { draftFrom, draftTotal, scoreInput, setCriterion, toggleCriterion } from "./score-draft.ts";

const rubric = [
  { id: "cutting", label: "Cutting", points: 30 },
  { id: "color", label: "Color", points: 30 },
  { id: "lighting", label: "Lighting", points: 40 },
];
const graded: CriterionResult[] = [
  { id: "cutting", label: "Cutting", points: 30, maxPoints: 30, comment: "kept", pending: false },
  { id: "color", label: "Color", points: 12.5, maxPoints: 30, comment: "ΔE 20", pending: false },
  { id: "lighting", label: "Lighting", points: 0, maxPoints: 40, comment: "off", pending: false },
];

describe("the score draft", () => {
  it("starts from the grader's points, without its sentences as the person's comments", () => {
    const d = draftFrom(rubric, graded, 42.5, 0, "");
    expect(d.criteria.map((c) => [c.points, c.comment, c.changed])).toEqual([
      [30, "", false],
      [12.5, "", false],
      [0, "", false],
    ]);
    expect(draftTotal(d, 100)).toEqual({ raw: 42.5, clamped: 42.5 });
  });

  it("toggles a criterion between full points and none", () => {
    const d = draftFrom(rubric, graded, 42.5, 0, "");
    expect(toggleCriterion(d, 2).criteria[2]!.points).toBe(40);
    expect(toggleCriterion(d, 0).criteria[0]!.points).toBe(0);
    // A partial score goes to full first.
    expect(toggleCriterion(d, 1).criteria[1]!.points).toBe(30);
    expect(toggleCriterion(toggleCriterion(d, 2), 2).criteria[2]!.points).toBe(0);
    expect(toggleCriterion(d, 7)).toBe(d);
  });

  it("adds the adjustment and clamps the total to 0..max", () => {
    const d = draftFrom(rubric, graded, 42.5, 0, "");
    expect(draftTotal({ ...d, adjustment: -5 }, 100)).toEqual({ raw: 37.5, clamped: 37.5 });
    expect(draftTotal({ ...d, adjustment: -50 }, 100)).toEqual({ raw: -7.5, clamped: 0 });
    expect(draftTotal({ ...toggleCriterion(d, 2), adjustment: 30 }, 100)).toEqual({ raw: 112.5, clamped: 100 });
  });

  it("reads a stored total as the points before its adjustment", () => {
    expect(draftFrom([], [], 55, 5, "").total).toBe(50);
  });

  it("becomes the score body: criteria with the person's comments, the adjustment only when given", () => {
    const d = setCriterion(draftFrom(rubric, graded, 42.5, 0, "Well done."), 1, { comment: "Close enough." });
    expect(scoreInput(d)).toEqual({
      criteria: [
        { id: "cutting", points: 30, comment: "" },
        { id: "color", points: 12.5, comment: "Close enough." },
        { id: "lighting", points: 0, comment: "" },
      ],
      feedback: "Well done.",
    });
    expect(scoreInput({ ...draftFrom([], [], 60, 0, ""), adjustment: -10 })).toEqual({
      points: 60,
      feedback: "",
      adjustment: -10,
    });
  });
});
