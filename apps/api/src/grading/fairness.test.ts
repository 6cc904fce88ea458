import { describe, expect, it } from "vitest";
import { judge, ruleBreaks, type JudgedAnswer } from "./fairness.ts";

const answer = (group: JudgedAnswer["group"], percent: number, extra: Partial<JudgedAnswer> = {}): JudgedAnswer => ({
  group,
  label: group,
  percent,
  criteria: [],
  ...extra,
});

describe("the fairness rules", () => {
  it("lets the reference earn 90% and no less", () => {
    expect(ruleBreaks(answer("reference", 90), null)).toEqual([]);
    expect(ruleBreaks(answer("reference", 89.9), null)).toEqual([
      { rule: "reference", message: "reference earns 89.9%, under 90%" },
    ]);
  });

  it("lets doing nothing earn 70% and no more, and at least 20 points under the reference", () => {
    expect(ruleBreaks(answer("start", 70), 90)).toEqual([]);
    expect(ruleBreaks(answer("start", 70.5), 100)).toEqual([{ rule: "start", message: "start earns 70.5%, over 70%" }]);
    expect(ruleBreaks(answer("start", 65), 84)).toEqual([
      { rule: "start", message: "start earns 65%, less than 20 points under the reference's 84%" },
    ]);
  });

  it("wants a broken criterion to lose three quarters of its points and the others to keep 80% of theirs", () => {
    const broken = (own: number, other: number) =>
      answer("broken", 0, {
        label: "color broken",
        brokenCriterionId: "color",
        criteria: [
          { criterionId: "color", points: own, maxPoints: 40 },
          { criterionId: "view", points: other, maxPoints: 60 },
        ],
      });
    expect(ruleBreaks(broken(10, 48), null)).toEqual([]);
    expect(ruleBreaks(broken(10.5, 47.5), null).map((b) => b.message)).toEqual([
      "color broken still earns 10.5 of color's 40 points (at most 10)",
      "color broken loses points on other criteria too: they keep 47.5 of 60 (at least 48)",
    ]);
  });

  it("keeps small slips at 80% or more and random settings at 60% or less", () => {
    expect(ruleBreaks(answer("perturbed", 80), null)).toEqual([]);
    expect(ruleBreaks(answer("perturbed", 79), null).map((b) => b.rule)).toEqual(["perturbed"]);
    expect(ruleBreaks(answer("random", 60), null)).toEqual([]);
    expect(ruleBreaks(answer("random", 61), null).map((b) => b.rule)).toEqual(["random"]);
  });

  it("calls a rubric unfair only for the reference and doing nothing, and lists every broken rule", () => {
    const warned = judge(
      [answer("reference", 95), answer("perturbed", 50), answer("random", 90), answer("start", 10)],
      100,
    );
    expect(warned.fair).toBe(true);
    expect(warned.warnings).toEqual([
      "perturbed earns 50%, under 80% for a small slip",
      "random earns 90%, over 60% for random settings",
    ]);
    expect(warned.answers.map((a) => a.warning !== null)).toEqual([false, true, true, false]);

    const unfair = judge([answer("reference", 95), answer("start", 80)], 100);
    expect(unfair.fair).toBe(false);
    expect(unfair.warnings).toEqual(["start earns 80%, over 70%"]);
  });

  it("judges each variant's starting state against that variant's reference", () => {
    const rows = [
      { ...answer("reference", 100), question: "" },
      { ...answer("reference", 85), question: "variant:b" },
      { ...answer("start", 70), question: "variant:b" },
    ];
    const j = judge(rows, 100);
    expect(j.fair).toBe(false);
    expect(j.warnings).toEqual([
      "reference earns 85%, under 90%",
      "start earns 70%, less than 20 points under the reference's 85%",
    ]);
  });

  it("finds a rubric with nothing automatic, or a table without a reference, unfair", () => {
    expect(judge([answer("reference", 0)], 0).fair).toBe(false);
    expect(judge([answer("start", 0)], 100).fair).toBe(false);
  });
});
