import { PlacementStatisticsSchema, type GroupStatistics } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { statisticsFixture } from "../fixtures/statistics-fixture.ts";
import { questionTable, splitQuestions, surveyTable, typeTable } from "./paper-tables.ts";

const reply = PlacementStatisticsSchema.parse(statisticsFixture());

/** The fixture's groups with Q2 replaced: ten students, seven 100 and three 0, out of `max` points. */
function withQ2(max: number): GroupStatistics[] {
  return reply.groups.map((g) => ({
    ...g,
    questions: g.questions.map((q, i) =>
      i === 1
        ? {
            ...q,
            maxPoints: max,
            mean: 0.7 * max,
            meanPercent: 70,
            sdPopulation: Math.sqrt(0.21) * max,
            sdSample: null,
          }
        : q,
    ),
  }));
}

describe("the paper's Tables 3 and 4", () => {
  it("prints Q2 as the paper does: 70.00 and the population SD 45.83, in percent of the question's points", () => {
    for (const max of [100, 10]) {
      const t = questionTable(withQ2(max), 0, 11, false);
      expect(t.columns).toEqual(["Q1", "Q2", "Q3", "Q4", "Q5", "Q6", "Q7", "Q8", "Q9", "Q10", "Q11"]);
      expect(t.blocks[0]!.rows!.map((r) => [r.name, r.cells[1]])).toEqual([
        ["Avg Score", "70.00"],
        ["Std Dev", "45.83"],
      ]);
    }
  });

  it("splits 21 questions 11 and 10, the second with the whole test from the types' all row", () => {
    expect(splitQuestions(21)).toEqual([11, 21]);
    // Points-weighted, the test's mean differs from the mean over questions when points differ; the paper's is the latter.
    const groups = reply.groups.map((g) => ({ ...g, test: { ...g.test, meanPercent: 12.34, sdPopulation: 5.67 } }));
    const t = questionTable(groups, 11, 21, true);
    expect(t.columns).toEqual(["Q12", "Q13", "Q14", "Q15", "Q16", "Q17", "Q18", "Q19", "Q20", "Q21", "Q1-Q21"]);
    const all = reply.groups[0]!.types.find((x) => x.type === "all")!;
    expect(t.blocks[0]!.rows![0]!.cells.at(-1)).toBe(all.meanPercent!.toFixed(2));
    expect(t.blocks[0]!.rows![1]!.cells.at(-1)).toBe(all.sdPopulation!.toFixed(2));
    expect(t.blocks.map((b) => [b.key, b.n])).toEqual([
      ["all", 19],
      ["yes", 11],
      ["no", 8],
    ]);
  });

  it("shows a dash for a figure that does not exist", () => {
    const g = withQ2(100).map((x) => ({
      ...x,
      questions: x.questions.map((q) => ({ ...q, meanPercent: null, sdPopulation: null })),
    }));
    expect(questionTable(g, 0, 2, false).blocks[0]!.rows![1]!.cells).toEqual(["—", "—"]);
  });
});

describe("the paper's Table 5", () => {
  it("has the paper's type columns and parameter tasks, each from its type row", () => {
    const t = typeTable(reply.groups);
    expect(t.columns).toEqual(["Data", "Non-Data", "Text", "Choice", "Parameter"]);
    const yes = reply.groups[1]!;
    const text = yes.types.find((x) => x.type === "text")!;
    expect(t.blocks[1]!.rows![0]!.cells[2]).toBe(text.meanPercent!.toFixed(2));
    expect(t.blocks[1]!.rows![1]!.cells[2]).toBe(text.sdPopulation!.toFixed(2));
  });
});

describe("the paper's Table 2", () => {
  it("has a column per category and all categories, and no figures for a group under 5 respondents", () => {
    const t = surveyTable(reply.survey!);
    expect(t.columns).toEqual(["Data Set", "User Interface", "General", "All Categories"]);
    const all = reply.survey!.groups[0]!;
    expect(t.blocks[0]!.rows).toEqual([
      { name: "Avg Rating", cells: all.categories.map((c) => c.mean!.toFixed(2)) },
      { name: "Std Dev", cells: all.categories.map((c) => c.sdPopulation!.toFixed(2)) },
    ]);
    expect(t.blocks[2]).toEqual({ key: "no", label: "No (VolVis-nonfamiliar)", n: 4, rows: null });
  });
});
