// The survey report's figures against values worked out by hand for a five-respondent fixture (the sums are
// written beside each expectation), with reverse coding, "not applicable", open text and the small-group rule.
import { SurveySchema, type SurveyAnswers } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { computeSurveyReport, cronbachAlpha, quantile, type ResponseRow } from "./survey-statistics.ts";

const survey = SurveySchema.parse({
  schemaVersion: 1,
  id: "fixture",
  title: "Fixture",
  categories: [
    { id: "bg", label: "Background", rated: false },
    { id: "a", label: "A" },
    { id: "b", label: "B" },
  ],
  items: [
    {
      id: "bg",
      label: "BG",
      kind: "choice",
      category: "bg",
      text: "?",
      options: [
        { id: "x", text: "X" },
        { id: "y", text: "Y" },
      ],
    },
    { id: "a1", label: "A1", kind: "likert", category: "a", text: "a1" },
    { id: "a2", label: "A2", kind: "likert", category: "a", text: "a2", reverse: true },
    { id: "b1", label: "B1", kind: "likert", category: "b", text: "b1" },
    { id: "t", label: "T", kind: "text", category: "b", text: "t" },
  ],
});

const answers: SurveyAnswers[] = [
  { bg: "x", a1: 5, a2: 1, b1: 4, t: "zebra" },
  { bg: "x", a1: 4, a2: 2, b1: "na", t: "apple" },
  { bg: "y", a1: 3, a2: 2, b1: 2 },
  { bg: "y", a1: 2, a2: 4, b1: 5, t: "  mango " },
  { bg: "x", a1: 1, a2: "na", b1: 3 },
];
const rows: ResponseRow[] = answers.map((a, i) => ({ userId: `u${i}`, answers: a }));

describe("survey report figures", () => {
  const all = computeSurveyReport(survey, false, rows, []).groups[0]!;
  const item = (id: string) => all.items.find((i) => i.itemId === id)!;
  const category = (id: string) => all.categories.find((c) => c.category === id)!;

  it("gives each Likert item n, N/A, mean, population SD and type-7 quartiles", () => {
    // 5,4,3,2,1: mean 3, SD sqrt(10/5); quartiles at positions 1, 2, 3 of the sorted values.
    expect(item("a1")).toMatchObject({ n: 5, notApplicable: 0, mean: 3, median: 3, q1: 2, q3: 4 });
    expect(item("a1").sdPopulation).toBeCloseTo(Math.SQRT2, 12);
    expect(item("a1").counts.map((c) => c.count)).toEqual([1, 1, 1, 1, 1]);
    // Reverse-coded: asked 1,2,2,4 (and one N/A) count as 5,4,4,2: mean 15/4, SD sqrt(4.75/4);
    // sorted 2,4,4,5: q1 at position 0.75 = 3.5, median at 1.5 = 4, q3 at 2.25 = 4.25.
    expect(item("a2")).toMatchObject({
      n: 4,
      notApplicable: 1,
      mean: 3.75,
      median: 4,
      q1: 3.5,
      q3: 4.25,
      reverse: true,
    });
    expect(item("a2").sdPopulation).toBeCloseTo(Math.sqrt(4.75 / 4), 12);
    // The bars show the answers as asked, before reverse coding.
    expect(item("a2").counts).toEqual([
      { key: "1", label: "Strongly disagree", count: 1 },
      { key: "2", label: "Disagree", count: 2 },
      { key: "3", label: "Neutral", count: 0 },
      { key: "4", label: "Agree", count: 1 },
      { key: "5", label: "Strongly agree", count: 0 },
    ]);
    // N/A left out: 4,2,5,3.
    expect(item("b1")).toMatchObject({ n: 4, notApplicable: 1, mean: 3.5 });
    expect(item("b1").sdPopulation).toBeCloseTo(Math.sqrt(5 / 4), 12);
  });

  it("gives per category the mean and SD over respondents of their own means, and Cronbach's alpha", () => {
    // Respondents' means of a1 and a2 (reversed): 5, 4, 3.5, 2, 1 (the last rated a1 only).
    expect(category("a")).toMatchObject({ items: 2, n: 5 });
    expect(category("a").mean).toBeCloseTo(3.1, 12);
    expect(category("a").sdPopulation).toBeCloseTo(Math.sqrt(10.2 / 5), 12);
    // Alpha over the four who rated both: item variances 5/3 and 4.75/3, total variance 18.75/3:
    // 2 (1 - 9.75 / 18.75) = 0.96.
    expect(category("a").cronbachAlpha).toBeCloseTo(0.96, 12);
    // One item: no alpha; the open text item of the category is not a rating.
    expect(category("b")).toMatchObject({ items: 1, n: 4, mean: 3.5, cronbachAlpha: null });
    // "all": means 14/3, 4, 3, 3, 2 -> 10/3, SD sqrt(38/45); alpha over the three who rated all three items:
    // each item's variance 7/3, the totals' 25/3: 3/2 (1 - 7 / (25/3)) = 0.24.
    expect(category("all")).toMatchObject({ label: "All categories", items: 3, n: 5 });
    expect(category("all").mean).toBeCloseTo(10 / 3, 12);
    expect(category("all").sdPopulation).toBeCloseTo(Math.sqrt(38 / 45), 12);
    expect(category("all").cronbachAlpha).toBeCloseTo(0.24, 12);
    // The background category is not rated, so it has no row.
    expect(all.categories.map((c) => c.category)).toEqual(["a", "b", "all"]);
  });

  it("counts choices per option and lists open answers sorted, trimmed, blanks left out", () => {
    expect(item("bg")).toMatchObject({
      n: 5,
      mean: null,
      counts: [
        { key: "x", count: 3 },
        { key: "y", count: 2 },
      ],
    });
    expect(all.openAnswers).toEqual([{ itemId: "t", texts: ["apple", "mango", "zebra"] }]);
    expect(item("t")).toMatchObject({ n: 3, counts: [] });
  });

  it("suppresses every group under five respondents, the all group too", () => {
    const split = computeSurveyReport(survey, false, rows, [
      { key: "x", label: "X", members: (r) => r.answers["bg"] === "x" },
    ]);
    expect(split.groups.map((g) => [g.key, g.respondents, g.suppressed])).toEqual([
      ["all", 5, false],
      ["x", 3, true],
    ]);
    expect(split.groups[1]).toMatchObject({ categories: [], items: [], openAnswers: [] });
    const four = computeSurveyReport(survey, true, rows.slice(0, 4), []);
    expect(four).toMatchObject({ respondents: 4, anonymous: true });
    expect(four.groups).toEqual([
      {
        key: "all",
        label: "All respondents",
        respondents: 4,
        suppressed: true,
        categories: [],
        items: [],
        openAnswers: [],
      },
    ]);
  });
});

describe("helpers", () => {
  it("interpolates quantiles linearly (type 7)", () => {
    expect(quantile([1, 2, 3, 4], 0.25)).toBe(1.75);
    expect(quantile([7], 0.75)).toBe(7);
    expect(quantile([], 0.5)).toBeNull();
  });
  it("gives Cronbach's alpha 1 for items that agree perfectly and null below 2 items or 3 rows", () => {
    expect(
      cronbachAlpha([
        [1, 1],
        [3, 3],
        [5, 5],
      ]),
    ).toBeCloseTo(1, 12);
    expect(cronbachAlpha([[1], [3], [5]])).toBeNull();
    expect(
      cronbachAlpha([
        [1, 2],
        [3, 4],
      ]),
    ).toBeNull();
  });
});
