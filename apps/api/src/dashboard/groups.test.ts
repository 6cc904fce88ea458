// Grouping identical answers: exact keys, deterministic order, NFKC and Unicode-aware case and punctuation.
import type { CriterionResult } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { criteriaKey, groupAnswers, groupId, normalizeText, textKey } from "./groups.ts";

const result = (id: string, points: number, extra: Partial<CriterionResult> = {}): CriterionResult => ({
  id,
  label: id,
  points,
  maxPoints: 30,
  comment: "",
  pending: false,
  ...extra,
});

describe("parameter answers", () => {
  it("are the same when every criterion has the same points, whatever the order or the sentences", () => {
    const a = criteriaKey([result("cutting", 30), result("color", 0, { comment: "ΔE 23" })]);
    const b = criteriaKey([result("color", 0, { comment: "ΔE 41" }), result("cutting", 30)]);
    expect(a).toBe(b);
    expect(a).toBe('[["color",0],["cutting",30]]');
  });

  it("differ when one criterion's points differ, even slightly", () => {
    expect(criteriaKey([result("a", 10), result("b", 5)])).not.toBe(criteriaKey([result("a", 10), result("b", 5.5)]));
  });

  it("never group while a criterion waits for a person, or without criteria", () => {
    expect(criteriaKey([result("a", 10), result("manual", 0, { pending: true })])).toBeNull();
    expect(criteriaKey([])).toBeNull();
  });
});

describe("text answers", () => {
  it("set aside case, whitespace, punctuation and compatibility forms", () => {
    expect(normalizeText("  Ray-Casting!\n\tworks. ")).toBe("raycasting works");
    expect(normalizeText("Ｒａｙ　ｃａｓｔｉｎｇ")).toBe("ray casting");
    expect(normalizeText("ÉCHANTILLONNAGE « trilinéaire »")).toBe("échantillonnage trilinéaire");
    expect(normalizeText("ﬁne")).toBe("fine");
  });

  it("keep symbols and letters that differ", () => {
    expect(normalizeText("a < b")).not.toBe(normalizeText("a > b"));
    expect(normalizeText("résumé")).not.toBe(normalizeText("resume"));
  });

  it("do not group when empty", () => {
    expect(textKey(" ... ")).toBeNull();
    expect(textKey("Yes.")).toBe("yes");
  });
});

describe("groups", () => {
  const items = [
    { attemptId: "a1", key: "x", summary: "first x" },
    { attemptId: "a2", key: "y", summary: "first y" },
    { attemptId: "a3", key: null, summary: "" },
    { attemptId: "a4", key: "x", summary: "second x" },
    { attemptId: "a5", key: "z", summary: "only z" },
    { attemptId: "a6", key: "y", summary: "second y" },
    { attemptId: "a7", key: "x", summary: "third x" },
    { attemptId: "a8", key: null, summary: "" },
  ];

  it("hold two or more answers with equal keys, in the order of their first member, members in queue order", () => {
    expect(groupAnswers(items)).toEqual([
      { id: groupId("x"), attemptIds: ["a1", "a4", "a7"], summary: "first x" },
      { id: groupId("y"), attemptIds: ["a2", "a6"], summary: "first y" },
    ]);
  });

  it("are the same on every run, and their ids do not depend on the members", () => {
    expect(groupAnswers(items)).toEqual(groupAnswers([...items]));
    expect(groupAnswers(items.slice(0, 4))[0]!.id).toBe(groupAnswers(items)[0]!.id);
    expect(groupId("x")).toMatch(/^[0-9a-f]{16}$/);
  });
});
