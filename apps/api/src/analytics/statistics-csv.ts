// The statistics tables as CSV (RFC 4180: fields quoted where they hold a comma, a quote or a line break, quotes
// doubled, CRLF line ends), one function per table, each with a `group` column first and a header row. Numbers are
// printed to 4 decimals with trailing zeros dropped (the JSON keeps full precision); a missing figure is an empty
// cell. Text a person wrote (question titles, option texts, group names, survey items) that a spreadsheet would run
// as a formula gets a leading apostrophe (docs/statistics.md "CSV").
import type { GroupStatistics, PlacementStatistics, StatisticsTable, SurveyReport } from "@volumevisual/quiz-schema";

type Cell = string | number | boolean | null;

/** Spreadsheets run a cell that starts with one of these as a formula (OWASP "CSV Injection"). */
const FORMULA_START = /^[=+\-@\t\r]/;

/** Text a person wrote, made safe to open in a spreadsheet. */
export const text = (s: string): string => (FORMULA_START.test(s) ? `'${s}` : s);

export const CSV_DECIMALS = 4;

function field(v: Cell): string {
  if (v === null) return "";
  if (typeof v === "boolean") return v ? "true" : "false";
  if (typeof v === "number") {
    if (!Number.isFinite(v)) return "";
    // `+ 0` turns -0 into 0.
    return String(Number(v.toFixed(CSV_DECIMALS)) + 0);
  }
  return /[",\r\n]/.test(v) ? `"${v.replace(/"/g, '""')}"` : v;
}

export function csv(header: readonly string[], rows: readonly (readonly Cell[])[]): string {
  return [header, ...rows].map((r) => r.map(field).join(",")).join("\r\n") + "\r\n";
}

export function questionsCsv(groups: readonly GroupStatistics[]): string {
  const header = [
    "group",
    "question",
    "title",
    "kind",
    "datasetRelated",
    "maxPoints",
    "n",
    "mean",
    "meanPercent",
    "sdPopulation",
    "sdSample",
    "median",
    "min",
    "max",
    "facility",
    "discrimination",
    "discriminativeEfficiency",
    "flags",
    "auto",
    "grader",
    "staff",
    "pending",
  ];
  return csv(
    header,
    groups.flatMap((g) =>
      g.questions.map((q) => [
        text(g.label),
        q.questionId,
        text(q.title),
        q.kind,
        q.datasetRelated,
        q.maxPoints,
        q.n,
        q.mean,
        q.meanPercent,
        q.sdPopulation,
        q.sdSample,
        q.median,
        q.min,
        q.max,
        q.facility,
        q.discrimination,
        q.discriminativeEfficiency,
        q.flags.join(" "),
        q.sources.auto,
        q.sources.grader,
        q.sources.staff,
        q.pending,
      ]),
    ),
  );
}

export function typesCsv(groups: readonly GroupStatistics[]): string {
  return csv(
    ["group", "type", "label", "questions", "n", "meanPercent", "sdPopulation"],
    groups.flatMap((g) =>
      g.types.map((t) => [text(g.label), t.type, t.label, t.questions, t.n, t.meanPercent, t.sdPopulation]),
    ),
  );
}

export function optionsCsv(groups: readonly GroupStatistics[]): string {
  return csv(
    ["group", "question", "title", "option", "text", "correct", "count", "fraction", "pointBiserial"],
    groups.flatMap((g) =>
      g.questions.flatMap((q) =>
        (q.options ?? []).map((o) => [
          text(g.label),
          q.questionId,
          text(q.title),
          o.optionId,
          text(o.text),
          o.correct,
          o.count,
          o.fraction,
          o.pointBiserial,
        ]),
      ),
    ),
  );
}

export function criteriaCsv(groups: readonly GroupStatistics[]): string {
  return csv(
    [
      "group",
      "question",
      "title",
      "criterion",
      "label",
      "kind",
      "maxPoints",
      "n",
      "full",
      "partial",
      "meanPercent",
      "passRate",
    ],
    groups.flatMap((g) =>
      g.questions.flatMap((q) =>
        (q.criteria ?? []).map((c) => [
          text(g.label),
          q.questionId,
          text(q.title),
          c.criterionId,
          text(c.label),
          c.kind,
          c.maxPoints,
          c.n,
          c.full,
          c.partial,
          c.meanPercent,
          c.passRate,
        ]),
      ),
    ),
  );
}

/** The paper's Table 2: per survey group and category. A suppressed group (under 5 respondents) has empty figures. */
export function surveyCsv(survey: SurveyReport | null): string {
  return csv(
    ["group", "respondents", "suppressed", "category", "label", "items", "n", "mean", "sdPopulation", "cronbachAlpha"],
    (survey?.groups ?? []).flatMap((g) =>
      g.categories.map((c) => [
        text(g.label),
        g.respondents,
        g.suppressed,
        c.category,
        text(c.label),
        c.items,
        c.n,
        c.mean,
        c.sdPopulation,
        c.cronbachAlpha,
      ]),
    ),
  );
}

export function surveyItemsCsv(survey: SurveyReport | null): string {
  return csv(
    [
      "group",
      "item",
      "label",
      "text",
      "category",
      "kind",
      "reverse",
      "n",
      "notApplicable",
      "mean",
      "sdPopulation",
      "median",
      "q1",
      "q3",
    ],
    (survey?.groups ?? []).flatMap((g) =>
      g.items.map((i) => [
        text(g.label),
        i.itemId,
        text(i.label),
        text(i.text),
        i.category,
        i.kind,
        i.reverse,
        i.n,
        i.notApplicable,
        i.mean,
        i.sdPopulation,
        i.median,
        i.q1,
        i.q3,
      ]),
    ),
  );
}

export function statisticsCsv(stats: PlacementStatistics, table: StatisticsTable): string {
  switch (table) {
    case "questions":
      return questionsCsv(stats.groups);
    case "types":
      return typesCsv(stats.groups);
    case "options":
      return optionsCsv(stats.groups);
    case "criteria":
      return criteriaCsv(stats.groups);
    case "survey":
      return surveyCsv(stats.survey);
    case "survey-items":
      return surveyItemsCsv(stats.survey);
  }
}
