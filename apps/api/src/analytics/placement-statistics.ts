// The statistics of one group of rows (students, or attempts under "all attempts"): rows in, figures out, no
// database (load-statistics-rows.ts reads the rows). The formulas are Moodle's (item-statistics.ts); what counts and
// how a score still waiting is treated is written out in docs/statistics.md ("What is counted", "Scores still
// waiting"): every final score counts, whoever gave it; a question's own figures use every final score of it; the
// test's figures, discrimination and point-biserials use the rows whose every answer is final.
import type {
  CriterionResult,
  CriterionStatistics,
  GroupStatistics,
  MultipleChoiceQuestion,
  OptionStatistics,
  ParameterTask,
  Question,
  QuestionStatistics,
  ScoreSource,
  ScoreStatus,
  SingleChoiceQuestion,
  TestStatistics,
  TypeStatistics,
} from "@volumevisual/quiz-schema";
import {
  pointBiserial,
  summary,
  testStatistics,
  type TestStatistics as ItemTestStatistics,
} from "./item-statistics.ts";
import { parameterDistributions } from "./parameter-distributions.ts";
import { isDatasetRelated, QUESTION_TYPES } from "./question-types.ts";

export interface StatisticsCell {
  status: ScoreStatus;
  points: number | null;
  /** The question's maximum when it was scored (QuestionScore.maxPoints). */
  maxPoints: number;
  source: ScoreSource | null;
  /** The rubric criteria's results (QuestionScore.criteria) of a parameter task; [] for other questions. */
  criteria: readonly CriterionPoints[];
  /** The options a choice answer chose; [] when none was saved. */
  chosen: readonly string[];
  /** A saved parameter answer, as parameterDistributions reads it; null when none was saved. */
  parameterAnswer: unknown;
}

/** What the statistics read of a criterion's result (CriterionResultSchema). */
export type CriterionPoints = Pick<CriterionResult, "id" | "points" | "maxPoints" | "pending">;

export interface StatisticsRow {
  attemptId: string;
  userId: string;
  /** By question id; a question the attempt's quiz version did not have has no cell. */
  cells: ReadonlyMap<string, StatisticsCell>;
}

/** Moodle's flag thresholds (docs/statistics.md "Flags"): efficiency in percent, facility as a fraction. */
export const FLAG_THRESHOLDS = { lowEfficiency: 15, tooEasy: 0.95, tooHard: 0.05 } as const;

const HISTOGRAM_BINS = 10;
/** A criterion earned in full, to within float noise of its points. */
const FULL = 1e-9;

/** A final score: graded, with points. `pending` and `needs_review` wait for the grader or a person. */
export const isFinal = (c: StatisticsCell | undefined): c is StatisticsCell & { points: number } =>
  c !== undefined && c.status === "graded" && c.points !== null;

/**
 * The cell's points on the question's current maximum: a score given when the question was worth another maximum
 * (an older quiz version) is scaled, so a facility stays a fraction of one maximum.
 */
export const markOf = (q: Question, c: StatisticsCell & { points: number }): number =>
  c.maxPoints > 0 && c.maxPoints !== q.points ? (c.points * q.points) / c.maxPoints : c.points;

const mean = (xs: readonly number[]) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : null);

function histogram(percents: readonly number[]): TestStatistics["histogram"] {
  const bins = Array.from({ length: HISTOGRAM_BINS }, (_, i) => ({ from: i * 10, to: i * 10 + 10, count: 0 }));
  for (const p of percents) {
    const i = Math.min(HISTOGRAM_BINS - 1, Math.max(0, Math.floor(p / 10)));
    bins[i]!.count++;
  }
  return bins;
}

/** PrairieLearn's score per fifth: rows sorted by total, split into five as evenly as can be, lowest first. */
function fifths(percents: readonly number[]): (number | null)[] {
  const sorted = [...percents].sort((a, b) => a - b);
  const n = sorted.length;
  return Array.from({ length: 5 }, (_, k) =>
    mean(sorted.slice(Math.floor((k * n) / 5), Math.floor(((k + 1) * n) / 5))),
  );
}

function testFigures(
  questions: readonly Question[],
  rows: readonly StatisticsRow[],
  complete: readonly StatisticsRow[],
  totals: readonly number[],
  items: ItemTestStatistics | null,
): TestStatistics {
  const maxScore = questions.reduce((n, q) => n + q.points, 0);
  const s = totals.length ? summary(totals) : null;
  const percents = totals.map((t) => (maxScore > 0 ? (100 * t) / maxScore : 0));
  let pendingAnswers = 0;
  for (const r of rows)
    for (const q of questions) if (r.cells.has(q.id) && !isFinal(r.cells.get(q.id))) pendingAnswers++;
  return {
    n: complete.length,
    students: new Set(complete.map((r) => r.userId)).size,
    maxScore,
    mean: s?.mean ?? null,
    meanPercent: s && maxScore > 0 ? (100 * s.mean) / maxScore : null,
    median: s?.median ?? null,
    min: s?.min ?? null,
    max: s?.max ?? null,
    sdPopulation: s?.sdPopulation ?? null,
    sdSample: s?.sdSample ?? null,
    cronbachAlpha: items?.cic ?? null,
    errorRatio: items?.errorRatio ?? null,
    standardError: items?.standardError ?? null,
    histogram: histogram(percents),
    fifths: fifths(percents),
    pendingAnswers,
  };
}

function optionFigures(
  q: SingleChoiceQuestion | MultipleChoiceQuestion,
  counted: readonly StatisticsRow[],
  complete: readonly StatisticsRow[],
  restOfTest: readonly number[],
): OptionStatistics[] {
  const correct = new Set(q.kind === "single-choice" ? [q.correct] : q.correct);
  const choicesOf = (r: StatisticsRow) => new Set(r.cells.get(q.id)?.chosen ?? []);
  const countedChoices = counted.map(choicesOf);
  const answered = countedChoices.filter((c) => c.size > 0).length;
  const completeChoices = complete.map(choicesOf);
  return q.options.map((o) => {
    const count = countedChoices.filter((c) => c.has(o.id)).length;
    return {
      optionId: o.id,
      text: o.text,
      correct: correct.has(o.id),
      count,
      fraction: answered > 0 ? count / answered : null,
      pointBiserial: pointBiserial(
        completeChoices.map((c) => c.has(o.id)),
        restOfTest,
      ),
    };
  });
}

function criterionFigures(q: ParameterTask, counted: readonly StatisticsRow[]): CriterionStatistics[] {
  return q.rubric.criteria.map((c) => {
    const results = counted.flatMap((r) => r.cells.get(q.id)!.criteria.filter((x) => x.id === c.id && !x.pending));
    const full = results.filter((x) => x.points >= x.maxPoints - FULL).length;
    const partial = results.filter((x) => x.points > 0 && x.points < x.maxPoints - FULL).length;
    return {
      criterionId: c.id,
      label: c.label,
      kind: c.kind,
      maxPoints: c.points,
      n: results.length,
      full,
      partial,
      meanPercent: mean(results.map((x) => (x.maxPoints > 0 ? (100 * x.points) / x.maxPoints : 0))),
      passRate: results.length ? full / results.length : null,
    };
  });
}

function flagsOf(facility: number | null, discrimination: number | null, efficiency: number | null) {
  const flags: QuestionStatistics["flags"] = [];
  if (efficiency !== null && efficiency < FLAG_THRESHOLDS.lowEfficiency) flags.push("low-discriminative-efficiency");
  if (discrimination !== null && discrimination < 0) flags.push("negative-discrimination");
  if (facility !== null && facility > FLAG_THRESHOLDS.tooEasy) flags.push("too-easy");
  if (facility !== null && facility < FLAG_THRESHOLDS.tooHard) flags.push("too-hard");
  return flags;
}

function questionFigures(
  q: Question,
  j: number,
  rows: readonly StatisticsRow[],
  complete: readonly StatisticsRow[],
  completeMarks: readonly (readonly number[])[],
  totals: readonly number[],
  items: ItemTestStatistics | null,
): QuestionStatistics {
  const counted = rows.filter((r) => isFinal(r.cells.get(q.id)));
  const marks = counted.map((r) => markOf(q, r.cells.get(q.id) as StatisticsCell & { points: number }));
  const pending = rows.filter((r) => r.cells.has(q.id) && !isFinal(r.cells.get(q.id))).length;
  const sources = { auto: 0, grader: 0, staff: 0 };
  for (const r of counted) {
    const source = r.cells.get(q.id)!.source;
    if (source) sources[source]++;
  }
  const s = marks.length ? summary(marks) : null;
  const fraction = s ? s.mean / q.points : null;
  const item = items?.items[j];
  const discrimination = item?.discriminationIndex ?? null;
  const efficiency = item?.discriminativeEfficiency ?? null;
  const restOfTest = totals.map((t, i) => t - completeMarks[i]![j]!);
  const answers = counted.flatMap((r) => {
    const a = r.cells.get(q.id)!.parameterAnswer;
    return a === null ? [] : [a];
  });
  return {
    questionId: q.id,
    title: q.title ?? q.id,
    kind: q.kind,
    datasetRelated: isDatasetRelated(q),
    maxPoints: q.points,
    n: marks.length,
    mean: s?.mean ?? null,
    meanPercent: fraction === null ? null : 100 * fraction,
    sdPopulation: s?.sdPopulation ?? null,
    sdSample: s?.sdSample ?? null,
    median: s?.median ?? null,
    min: s?.min ?? null,
    max: s?.max ?? null,
    facility: fraction === null ? null : 100 * fraction,
    discrimination,
    discriminativeEfficiency: efficiency,
    flags: flagsOf(fraction, discrimination, efficiency),
    sources,
    pending,
    histogram: histogram(marks.map((m) => (100 * m) / q.points)),
    options:
      q.kind === "single-choice" || q.kind === "multiple-choice"
        ? optionFigures(q, counted, complete, restOfTest)
        : null,
    criteria: q.kind === "parameter-task" ? criterionFigures(q, counted) : null,
    parameters: q.kind === "parameter-task" ? parameterDistributions(q, answers) : null,
  };
}

/**
 * The paper's Table 5: each row's mean percent over the questions of a type, counted where every one of them has a
 * final score; then the mean and population SD of those over the rows.
 */
function typeFigures(questions: readonly Question[], rows: readonly StatisticsRow[]): TypeStatistics[] {
  return QUESTION_TYPES.map(({ type, label, includes }) => {
    const qs = questions.filter(includes);
    const perRow = qs.length
      ? rows.flatMap((r) => {
          const percents: number[] = [];
          for (const q of qs) {
            const c = r.cells.get(q.id);
            if (!isFinal(c)) return [];
            percents.push((100 * markOf(q, c)) / q.points);
          }
          return [mean(percents)!];
        })
      : [];
    const s = perRow.length ? summary(perRow) : null;
    return {
      type,
      label,
      questions: qs.length,
      n: perRow.length,
      meanPercent: s?.mean ?? null,
      sdPopulation: s?.sdPopulation ?? null,
    };
  });
}

/** Every figure of one group: the test, each question (in the quiz's order) and each question type. */
export function groupStatistics(
  questions: readonly Question[],
  rows: readonly StatisticsRow[],
  group: { key: string; label: string },
): GroupStatistics {
  const complete = rows.filter((r) => questions.every((q) => isFinal(r.cells.get(q.id))));
  const completeMarks = complete.map((r) =>
    questions.map((q) => markOf(q, r.cells.get(q.id) as StatisticsCell & { points: number })),
  );
  const totals = completeMarks.map((m) => m.reduce((a, b) => a + b, 0));
  const items =
    complete.length > 0
      ? testStatistics(
          questions.map((q) => ({ id: q.id, maxMark: q.points })),
          completeMarks,
        )
      : null;
  return {
    key: group.key,
    label: group.label,
    test: testFigures(questions, rows, complete, totals, items),
    questions: questions.map((q, j) => questionFigures(q, j, rows, complete, completeMarks, totals, items)),
    types: typeFigures(questions, rows),
  };
}
