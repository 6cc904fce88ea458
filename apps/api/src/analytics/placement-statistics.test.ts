// The figures of one group from hand-made rows. Expected values were computed independently with NumPy (np.std
// with ddof 0 and 1, np.corrcoef) or by hand, not with this module; the six-row fixture is fixtures/six-attempts.ts.
import { readFileSync } from "node:fs";
import { type CriterionResult, type ParameterTask, type Question } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { sixAttemptQuiz, SIX_ATTEMPT_MARKS } from "./fixtures/six-attempts.ts";
import { groupStatistics, type StatisticsCell, type StatisticsRow } from "./placement-statistics.ts";

const six = (x: number | null | undefined) => (x === null || x === undefined ? null : Number(x.toFixed(6)));

const quiz = sixAttemptQuiz("fixture", "Fixture");
const questions = quiz.questions;

const cell = (points: number | null, extra: Partial<StatisticsCell> = {}): StatisticsCell => ({
  status: points === null ? "pending" : "graded",
  points,
  maxPoints: 1,
  source: points === null ? null : "staff",
  criteria: [],
  chosen: [],
  parameterAnswer: null,
  ...extra,
});

function row(id: string, cells: Record<string, StatisticsCell>, userId = `u-${id}`): StatisticsRow {
  return { attemptId: id, userId, cells: new Map(Object.entries(cells)) };
}

// The six attempts of fixtures/six-attempts.ts: a (1 point, the choice x is correct), b (1 point), c (2 points).
const MARKS = SIX_ATTEMPT_MARKS;
const CHOICES = ["x", "x", "y", "z", "x", "x"];
const fixtureRows = MARKS.map((m, i) =>
  row(`r${i}`, {
    a: cell(m[0]!, { source: "auto", chosen: [CHOICES[i]!] }),
    b: cell(m[1]!, { source: "staff" }),
    c: cell(m[2]!, { maxPoints: 2, source: i % 2 ? "grader" : "staff" }),
  }),
);

describe("the paper's Table 3, Q2 for the VolVis-familiar group", () => {
  const q2: Question[] = parseQuizYaml(
    readFileSync(new URL("../../../../quizzes/volumevisual-paper.yaml", import.meta.url), "utf8"),
    "volumevisual-paper.yaml",
  ).questions.filter((q) => q.id === "q2");
  const rows = [100, 100, 0, 100, 100, 0, 100, 100, 0, 100].map((p, i) =>
    row(`s${i}`, { q2: cell(p, { maxPoints: 100, source: "auto" }) }),
  );
  const g = groupStatistics(q2, rows, { key: "all", label: "All" });
  const q = g.questions[0]!;

  it("is 70.00 with population SD 45.83 and sample SD 48.30 over ten students", () => {
    expect([q.n, q.mean!.toFixed(2), q.sdPopulation!.toFixed(2), q.sdSample!.toFixed(2)]).toEqual([
      10,
      "70.00",
      "45.83",
      "48.30",
    ]);
    expect([q.meanPercent, q.facility, q.median, q.min, q.max]).toEqual([70, 70, 100, 0, 100]);
    expect(q.histogram.map((b) => b.count)).toEqual([3, 0, 0, 0, 0, 0, 0, 0, 0, 7]);
    expect(q.sources).toEqual({ auto: 10, grader: 0, staff: 0 });
  });
});

describe("the six-row fixture", () => {
  const g = groupStatistics(questions, fixtureRows, { key: "all", label: "All" });

  it("gives each question's discrimination and efficiency, and the test's alpha, error ratio and SE (NumPy)", () => {
    expect(g.questions.map((q) => [six(q.discrimination), six(q.discriminativeEfficiency)])).toEqual([
      [50, 57.142857],
      [15.617376, 20],
      [64.705882, 64.705882],
    ]);
    expect([six(g.test.cronbachAlpha), six(g.test.errorRatio), six(g.test.standardError)]).toEqual([
      58.928571, 64.086994, 0.875595,
    ]);
    expect([g.test.n, g.test.students, g.test.maxScore, six(g.test.mean), g.test.median]).toEqual([
      6, 6, 4, 2.333333, 2.5,
    ]);
    expect([six(g.test.sdPopulation), six(g.test.sdSample), six(g.test.meanPercent)]).toEqual([
      1.247219, 1.36626, 58.333333,
    ]);
  });

  it("gives the facility in percent and each question's population and sample SD", () => {
    expect(g.questions.map((q) => [six(q.facility), six(q.sdPopulation), six(q.sdSample)])).toEqual([
      [66.666667, 0.471405, 0.516398],
      [50, 0.5, 0.547723],
      [58.333333, 0.687184, 0.752773],
    ]);
  });

  it("bins totals by tens of percent and gives the mean percent of each fifth", () => {
    // Totals in percent: 100, 50, 50, 0, 75, 75.
    expect(g.test.histogram.map((b) => b.count)).toEqual([1, 0, 0, 0, 0, 2, 0, 2, 0, 1]);
    expect(g.test.histogram[5]).toEqual({ from: 50, to: 60, count: 2 });
    expect(g.test.fifths).toEqual([0, 50, 50, 75, 87.5]);
  });

  it("counts options and correlates each with the rest of the test (NumPy)", () => {
    const options = g.questions[0]!.options!;
    expect(options.map((o) => [o.optionId, o.correct, o.count, six(o.fraction), six(o.pointBiserial)])).toEqual([
      ["x", true, 4, 0.666667, 0.5],
      ["y", false, 1, 0.166667, 0.158114],
      ["z", false, 1, 0.166667, -0.790569],
    ]);
    expect(g.questions[1]!.options).toBeNull();
  });

  it("counts who gave each score", () => {
    expect(g.questions.map((q) => q.sources)).toEqual([
      { auto: 6, grader: 0, staff: 0 },
      { auto: 0, grader: 0, staff: 6 },
      { auto: 0, grader: 3, staff: 3 },
    ]);
  });

  it("gives the paper's Table 5 per type: each row's mean percent, then mean and population SD (NumPy)", () => {
    const t = Object.fromEntries(
      g.types.map((x) => [x.type, [x.questions, x.n, six(x.meanPercent), six(x.sdPopulation)]]),
    );
    expect(t).toEqual({
      all: [3, 6, 58.333333, 31.549491],
      "data-set": [0, 0, null, null],
      "non-data-set": [3, 6, 58.333333, 31.549491],
      text: [2, 6, 54.166667, 33.592741],
      choice: [1, 6, 66.666667, 47.140452],
      parameter: [0, 0, null, null],
    });
  });
});

describe("scores still waiting", () => {
  // Row 3 (all zeros) has b waiting for a person; row 5's c waits for review after the grader.
  const rows = fixtureRows.map((r, i) =>
    i === 3
      ? row(r.attemptId, { ...Object.fromEntries(r.cells), b: cell(null) })
      : i === 5
        ? row(r.attemptId, { ...Object.fromEntries(r.cells), c: cell(1, { status: "needs_review", maxPoints: 2 }) })
        : r,
  );
  const g = groupStatistics(questions, rows, { key: "all", label: "All" });

  it("leaves a waiting answer out of its question and counts it as pending", () => {
    expect(g.questions.map((q) => [q.n, q.pending])).toEqual([
      [6, 0],
      [5, 1],
      [5, 1],
    ]);
    // b without row 3: 1, 0, 1, 0, 1.
    expect(g.questions[1]!.mean).toBe(0.6);
  });

  it("leaves rows with a waiting answer out of the test's figures and reports the waiting answers", () => {
    expect([g.test.n, g.test.pendingAnswers]).toEqual([4, 2]);
    // Totals of rows 0, 1, 2, 4: 4, 2, 2, 3.
    expect(g.test.mean).toBe(2.75);
    const all = g.types.find((t) => t.type === "all")!;
    expect(all.n).toBe(4);
    // Row 3 still counts for the choice type (its a is final).
    expect(g.types.find((t) => t.type === "choice")!.n).toBe(6);
  });
});

describe("flags", () => {
  it("flags a question everyone gets right as too easy, and one no one does as too hard", () => {
    const rows = MARKS.map((m, i) => row(`r${i}`, { a: cell(1), b: cell(0), c: cell(m[2]!, { maxPoints: 2 }) }));
    const g = groupStatistics(questions, rows, { key: "all", label: "All" });
    expect(g.questions.map((q) => q.flags)).toEqual([["too-easy"], ["too-hard"], []]);
    expect(g.questions[0]!.discrimination).toBeNull();
  });

  it("flags a discriminative efficiency below 15% and a negative discrimination", () => {
    // b is right exactly for the weakest rows: it runs against the rest of the test.
    const rows = MARKS.map((m, i) =>
      row(`r${i}`, { a: cell(m[0]!), b: cell(i === 3 || i === 2 ? 1 : 0), c: cell(m[2]!, { maxPoints: 2 }) }),
    );
    const b = groupStatistics(questions, rows, { key: "all", label: "All" }).questions[1]!;
    expect(b.discrimination!).toBeLessThan(0);
    expect(b.flags).toEqual(["low-discriminative-efficiency", "negative-discrimination"]);
  });
});

describe("an empty group", () => {
  it("has no figures but every table's shape", () => {
    const g = groupStatistics(questions, [], { key: "k", label: "Nobody" });
    expect([g.test.n, g.test.mean, g.test.cronbachAlpha, g.test.fifths]).toEqual([
      0,
      null,
      null,
      [null, null, null, null, null],
    ]);
    expect(g.questions.map((q) => [q.n, q.mean, q.discrimination])).toEqual([
      [0, null, null],
      [0, null, null],
      [0, null, null],
    ]);
    expect(g.questions[0]!.options!.map((o) => [o.count, o.fraction])).toEqual([
      [0, null],
      [0, null],
      [0, null],
    ]);
  });
});

describe("a version with another maximum", () => {
  it("scales its scores to the current maximum", () => {
    const rows = [row("r0", { c: cell(5, { maxPoints: 10 }) }), row("r1", { c: cell(2, { maxPoints: 2 }) })];
    const q = groupStatistics([questions[2]!], rows, { key: "all", label: "All" }).questions[0]!;
    expect([q.mean, q.facility]).toEqual([1.5, 75]);
  });
});

describe("rubric criteria of a parameter task", () => {
  const paper = parseQuizYaml(
    readFileSync(new URL("../../../../quizzes/volumevisual-paper.yaml", import.meta.url), "utf8"),
    "volumevisual-paper.yaml",
  );
  const q18 = paper.questions.find((q): q is ParameterTask => q.id === "q18" && q.kind === "parameter-task")!;
  const result = (id: string, points: number, maxPoints: number): CriterionResult => ({
    id,
    label: id,
    points,
    maxPoints,
    comment: "",
    pending: false,
  });
  const scored = (cutting: number, color: number) =>
    cell(cutting + color + 40, {
      maxPoints: 100,
      source: "grader",
      criteria: [
        result("cutting", cutting, 30),
        result("color", color, 30),
        result("lighting", 20, 20),
        result("distance", 20, 20),
      ],
    });
  const answered = { kind: "parameter-task", params: q18.reference };
  const rows = [
    row("r0", { q18: { ...scored(30, 30), parameterAnswer: answered } }),
    row("r1", { q18: { ...scored(0, 15), parameterAnswer: answered } }),
    row("r2", { q18: scored(0, 30) }),
    // A person scored it by points alone: no criteria to count.
    row("r3", { q18: cell(50, { maxPoints: 100, parameterAnswer: answered }) }),
    // Waiting: left out, its answer too.
    row("r4", { q18: cell(null, { maxPoints: 100, parameterAnswer: answered }) }),
  ];
  const q = groupStatistics([q18], rows, { key: "all", label: "All" }).questions[0]!;

  it("counts full, partial and the pass rate per criterion over the scored answers with a result", () => {
    expect(
      q.criteria!.map((c) => [
        c.criterionId,
        c.kind,
        c.maxPoints,
        c.n,
        c.full,
        c.partial,
        six(c.meanPercent),
        six(c.passRate),
      ]),
    ).toEqual([
      ["cutting", "cutting-box", 30, 3, 1, 0, 33.333333, 0.333333],
      ["color", "tf-color", 30, 3, 2, 1, 83.333333, 0.666667],
      ["lighting", "lighting-on", 20, 3, 3, 0, 100, 1],
      ["distance", "view-range", 20, 3, 3, 0, 100, 1],
    ]);
    expect([q.n, q.pending, q.options]).toEqual([4, 1, null]);
  });

  it("hands the counted answers' parameters to parameterDistributions", () => {
    const box = q.parameters!.find((p) => p.kind === "cutting-box")!;
    // r0, r1 and r3 saved an answer and are counted; r2 saved none; r4 waits.
    expect(box.values).toHaveLength(3);
    expect(box.values[0]).toEqual(box.reference);
  });
});
