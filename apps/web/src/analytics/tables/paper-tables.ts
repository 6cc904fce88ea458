// The paper's Tables 2-5 (its section 5) as rows of formatted cells, from the statistics reply: one block per group,
// an average row and a standard deviation row, population SD as the paper. Pure, so the printed numbers are tested.
import type { GroupStatistics, SurveyReport } from "@volumevisual/quiz-schema";
import { fixed2, toPercent } from "../format.ts";

export interface PaperBlock {
  key: string;
  label: string;
  /** Rows counted (students, or attempts), or respondents for the survey. */
  n: number;
  /** Null: the group is too small to show (the survey's fewer than 5 respondents). */
  rows: { name: string; cells: string[] }[] | null;
}

export interface PaperTable {
  columns: string[];
  blocks: PaperBlock[];
}

/** The question columns "Q1".."Qn" by position, as the paper numbers them. */
export const questionLabel = (index: number) => `Q${index + 1}`;

/**
 * Tables 3 and 4: Avg Score and Std Dev per question in percent of its points, `from` to `to` (0-based, end
 * excluded); `withOverall` adds "Q1-Qn": over students, each student's mean percent over all questions (the `all`
 * row of the types, which weighs every question alike as the paper's 100-point questions do).
 */
export function questionTable(
  groups: readonly GroupStatistics[],
  from: number,
  to: number,
  withOverall: boolean,
): PaperTable {
  const count = groups[0]?.questions.length ?? 0;
  const end = Math.min(to, count);
  const columns = Array.from({ length: Math.max(0, end - from) }, (_, i) => questionLabel(from + i));
  if (withOverall && count > 0) columns.push(`Q1-${questionLabel(count - 1)}`);
  return {
    columns,
    blocks: groups.map((g) => {
      const qs = g.questions.slice(from, end);
      const overall = g.types.find((t) => t.type === "all");
      const avg = qs.map((q) => fixed2(q.meanPercent));
      const sd = qs.map((q) => fixed2(toPercent(q.sdPopulation, q.maxPoints)));
      if (withOverall && count > 0) {
        avg.push(fixed2(overall?.meanPercent ?? null));
        sd.push(fixed2(overall?.sdPopulation ?? null));
      }
      return {
        key: g.key,
        label: g.label,
        n: g.test.n,
        rows: [
          { name: "Avg Score", cells: avg },
          { name: "Std Dev", cells: sd },
        ],
      };
    }),
  };
}

/** Table 3 takes the first half of the questions (Q1-Q11 of 21), Table 4 the rest and the whole test. */
export function splitQuestions(count: number): [number, number] {
  const half = Math.ceil(count / 2);
  return [half, count];
}

export const TYPE_COLUMNS = [
  { type: "data-set", label: "Data" },
  { type: "non-data-set", label: "Non-Data" },
  { type: "text", label: "Text" },
  { type: "choice", label: "Choice" },
  { type: "parameter", label: "Parameter" },
] as const;

/** Table 5: per question type, over students, each student's mean percent over the questions of that type. */
export function typeTable(groups: readonly GroupStatistics[]): PaperTable {
  return {
    columns: TYPE_COLUMNS.map((c) => c.label),
    blocks: groups.map((g) => {
      const of = (type: string) => g.types.find((t) => t.type === type);
      return {
        key: g.key,
        label: g.label,
        n: g.test.n,
        rows: [
          { name: "Avg Score", cells: TYPE_COLUMNS.map((c) => fixed2(of(c.type)?.meanPercent ?? null)) },
          { name: "Std Dev", cells: TYPE_COLUMNS.map((c) => fixed2(of(c.type)?.sdPopulation ?? null)) },
        ],
      };
    }),
  };
}

/**
 * Table 2: Avg Rating and Std Dev per survey category and "all categories", the columns in the report's order
 * (taken from the first group that shows figures). A suppressed group keeps its block with no rows.
 */
export function surveyTable(survey: SurveyReport): PaperTable {
  const shown = survey.groups.find((g) => !g.suppressed);
  const categories = shown ? shown.categories.map((c) => ({ id: c.category, label: c.label })) : [];
  return {
    columns: categories.map((c) => c.label),
    blocks: survey.groups.map((g) => {
      const of = (id: string) => g.categories.find((c) => c.category === id);
      return {
        key: g.key,
        label: g.label,
        n: g.respondents,
        rows: g.suppressed
          ? null
          : [
              { name: "Avg Rating", cells: categories.map((c) => fixed2(of(c.id)?.mean ?? null)) },
              { name: "Std Dev", cells: categories.map((c) => fixed2(of(c.id)?.sdPopulation ?? null)) },
            ],
      };
    }),
  };
}
