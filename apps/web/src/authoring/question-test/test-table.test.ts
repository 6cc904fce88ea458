import type { QuestionTestRow } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { criterionColumns, differenceText, groupRows, percentText } from "./test-table.ts";

const row = (
  group: QuestionTestRow["group"],
  label: string,
  criteria: [string, number, number][] = [],
): QuestionTestRow => ({
  group,
  label,
  points: 0,
  maxPoints: 100,
  percent: 0,
  criteria: criteria.map(([criterionId, points, maxPoints]) => ({ criterionId, points, maxPoints })),
  warning: null,
});

describe("the question test table", () => {
  it("groups rows in the table's order, keeping each group's order", () => {
    const rows = [
      row("random", "r1"),
      row("start", "s"),
      row("reference", "ref"),
      row("random", "r2"),
      row("broken", "b"),
    ];
    expect(groupRows(rows).map((g) => [g.group, g.rows.map((r) => r.label)])).toEqual([
      ["reference", ["ref"]],
      ["broken", ["b"]],
      ["start", ["s"]],
      ["random", ["r1", "r2"]],
    ]);
  });

  it("makes a column of every criterion in the order it first appears", () => {
    const rows = [
      row("reference", "a", [["view", 30, 30]]),
      row("broken", "b", [
        ["color", 0, 20],
        ["view", 30, 30],
      ]),
    ];
    expect(criterionColumns(rows)).toEqual([
      { id: "view", maxPoints: 30 },
      { id: "color", maxPoints: 20 },
    ]);
  });

  it("says percents to a tenth and differences with their sign", () => {
    expect(percentText(84.26)).toBe("84.3%");
    expect(differenceText(80, 100)).toBe("\u221220");
    expect(differenceText(100, 95.5)).toBe("+4.5");
    expect(differenceText(70, 70)).toBe("0");
    expect(differenceText(70, null)).toBe("new");
  });
});
