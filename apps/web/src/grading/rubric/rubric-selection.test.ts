import type { RubricItemVersion } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { withComment } from "./feedback-bridge.ts";
import { commonItems, parsePoints, partialCount, selectionPoints, toggled, versionWords } from "./rubric-selection.ts";

const items = [
  { id: "a", points: 5 },
  { id: "b", points: 3 },
  { id: "c", points: -2 },
];

describe("rubric selection", () => {
  it("adds up the selected items and the adjustment, within 0 and the maximum", () => {
    expect(selectionPoints(items, ["a", "b"], 0, 10)).toBe(8);
    expect(selectionPoints(items, ["a", "b", "c"], 0, 10)).toBe(6);
    expect(selectionPoints(items, ["c"], 0, 10)).toBe(0);
    expect(selectionPoints(items, ["a", "b"], 4, 10)).toBe(10);
    expect(selectionPoints(items, ["a"], -1.25, 10)).toBe(3.75);
    expect(selectionPoints(items, [], 0.1 + 0.2, 10)).toBe(0.3);
  });

  it("toggles an item on and off", () => {
    expect(toggled(["a"], "b")).toEqual(["a", "b"]);
    expect(toggled(["a", "b"], "a")).toEqual(["b"]);
  });

  it("finds the items every answer of a group has, and how many have the others", () => {
    const group = [{ itemIds: ["a", "b"] }, { itemIds: ["b", "c"] }, { itemIds: ["b"] }];
    expect(commonItems(group)).toEqual(["b"]);
    expect([partialCount(group, "a"), partialCount(group, "b"), partialCount(group, "c")]).toEqual([1, null, 1]);
    expect(partialCount(group, "z")).toBeNull();
    expect(commonItems([])).toEqual([]);
  });

  it("reads a version in words: points changed, by whom, why", () => {
    const v1: RubricItemVersion = {
      version: 1,
      points: 3,
      description: "Explains opacity",
      graderNote: "",
      changedBy: { id: "00000000-0000-4000-8000-000000000001", displayName: "Tess" },
      reason: "created",
      at: "2026-12-16T22:00:00.000Z",
    };
    const v2 = {
      ...v1,
      version: 2,
      points: 2,
      changedBy: { ...v1.changedBy!, displayName: "Ina" },
      reason: "too generous",
    };
    const v3 = { ...v2, version: 3, description: "Explains what opacity does", reason: "" };
    expect(versionWords(v1, undefined)).toBe("v1, +3 points, by Tess");
    expect(versionWords(v2, v1)).toBe("v2, +3 → +2 points, by Ina, too generous");
    expect(versionWords(v3, v2)).toBe('v3, reworded from "Explains opacity", by Ina');
  });

  it("reads typed points, refusing what is not a number", () => {
    expect(["3", "-2", "+1.5", "0,5", " 4 ", ".5"].map(parsePoints)).toEqual([3, -2, 1.5, 0.5, 4, 0.5]);
    expect(["", "abc", "1e3", "2-", "1001", "--1"].map(parsePoints)).toEqual([null, null, null, null, null, null]);
  });

  it("adds an inserted comment on a paragraph of its own", () => {
    expect(withComment("", "Good.")).toBe("Good.");
    expect(withComment("Clear answer.  \n", "Good.")).toBe("Clear answer.\n\nGood.");
  });
});
