// The survey report's figures from the responses alone (no database): per item, per category (the paper's Table 2:
// each respondent's mean over the category's ratings, then mean and population SD over respondents) and Cronbach's
// alpha per category, for everyone and for each group of a split. Groups under MIN_RESPONDENTS are suppressed.
// Formulas, the quantile method and the anonymity rules: docs/survey.md ("Reports", "Small groups").
import {
  LIKERT_LABELS,
  type Survey,
  type SurveyAnswers,
  type SurveyItem,
  type SurveyReport,
} from "@volumevisual/quiz-schema";
import { testStatistics } from "../analytics/item-statistics.ts";

/** Fewer respondents than this in a group (the "all" group too) and none of its figures is shown. */
export const MIN_RESPONDENTS = 5;

export interface ResponseRow {
  /** Null for an anonymous response. */
  userId: string | null;
  answers: SurveyAnswers;
}

/** Which groups, beyond "all", and who is in each. */
export interface GroupSpec {
  key: string;
  label: string;
  members: (r: ResponseRow) => boolean;
}

type GroupReport = SurveyReport["groups"][number];
type ItemReport = GroupReport["items"][number];
type CategoryReport = GroupReport["categories"][number];

const sum = (xs: readonly number[]) => xs.reduce((a, b) => a + b, 0);
const mean = (xs: readonly number[]) => (xs.length ? sum(xs) / xs.length : null);
function sdPopulation(xs: readonly number[]): number | null {
  const m = mean(xs);
  return m === null ? null : Math.sqrt(sum(xs.map((x) => (x - m) ** 2)) / xs.length);
}

/**
 * The p-quantile of sorted values by linear interpolation between closest ranks (Hyndman and Fan's type 7, the
 * default of R, NumPy and spreadsheets' QUARTILE.INC): position (n - 1) p, counted from 0.
 */
export function quantile(sorted: readonly number[], p: number): number | null {
  if (sorted.length === 0) return null;
  const pos = (sorted.length - 1) * p;
  const lo = Math.floor(pos);
  const hi = Math.min(lo + 1, sorted.length - 1);
  return sorted[lo]! + (sorted[hi]! - sorted[lo]!) * (pos - lo);
}

/** A rating as counted: 1-5 after reverse coding (6 - answer), or null for "na", blank or not a rating. */
export function ratingOf(item: SurveyItem, answers: SurveyAnswers): number | null {
  if (item.kind !== "likert") return null;
  const v = answers[item.id];
  if (typeof v !== "number") return null;
  return item.reverse ? 6 - v : v;
}

/** Cronbach's alpha (0-1; negative when the items disagree) of rows of ratings, each row rating every item. */
export function cronbachAlpha(rows: readonly (readonly number[])[]): number | null {
  const k = rows[0]?.length ?? 0;
  // testStatistics (Moodle's coefficient of internal consistency, in percent) needs 2 items and 3 rows.
  if (k < 2 || rows.length < 3) return null;
  const cic = testStatistics(
    Array.from({ length: k }, (_, j) => ({ id: String(j), maxMark: 5 })),
    rows,
  ).cic;
  return cic === null ? null : cic / 100;
}

function itemReport(item: SurveyItem, rows: readonly ResponseRow[]): ItemReport {
  const base = {
    itemId: item.id,
    label: item.label,
    text: item.text,
    category: item.category,
    kind: item.kind,
    reverse: item.kind === "likert" && item.reverse,
  };
  const none = { mean: null, sdPopulation: null, median: null, q1: null, q3: null };
  if (item.kind === "likert") {
    const asked = rows.map((r) => r.answers[item.id]).filter((v): v is number => typeof v === "number");
    const ratings = rows.map((r) => ratingOf(item, r.answers)).filter((v): v is number => v !== null);
    const sorted = [...ratings].sort((a, b) => a - b);
    return {
      ...base,
      n: ratings.length,
      notApplicable: rows.filter((r) => r.answers[item.id] === "na").length,
      mean: mean(ratings),
      sdPopulation: sdPopulation(ratings),
      median: quantile(sorted, 0.5),
      q1: quantile(sorted, 0.25),
      q3: quantile(sorted, 0.75),
      counts: LIKERT_LABELS.map((label, i) => ({
        key: String(i + 1),
        label,
        count: asked.filter((v) => v === i + 1).length,
      })),
    };
  }
  if (item.kind === "choice") {
    const chosen = rows.map((r) => r.answers[item.id]);
    return {
      ...base,
      n: chosen.filter((v) => item.options.some((o) => o.id === v)).length,
      notApplicable: 0,
      ...none,
      counts: item.options.map((o) => ({ key: o.id, label: o.text, count: chosen.filter((v) => v === o.id).length })),
    };
  }
  return { ...base, n: openTexts(item, rows).length, notApplicable: 0, ...none, counts: [] };
}

function openTexts(item: SurveyItem, rows: readonly ResponseRow[]): string[] {
  return rows
    .map((r) => r.answers[item.id])
    .filter((v): v is string => typeof v === "string" && v.trim() !== "")
    .map((v) => v.trim());
}

function categoryReport(
  id: string,
  label: string,
  items: readonly SurveyItem[],
  rows: readonly ResponseRow[],
): CategoryReport {
  const likert = items.filter((i) => i.kind === "likert");
  const perRespondent: number[] = [];
  const complete: number[][] = [];
  for (const r of rows) {
    const ratings = likert.map((i) => ratingOf(i, r.answers));
    const given = ratings.filter((v): v is number => v !== null);
    if (given.length > 0) perRespondent.push(mean(given)!);
    if (given.length === likert.length && likert.length > 0) complete.push(given);
  }
  return {
    category: id,
    label,
    items: likert.length,
    n: perRespondent.length,
    mean: mean(perRespondent),
    sdPopulation: sdPopulation(perRespondent),
    cronbachAlpha: cronbachAlpha(complete),
  };
}

function groupReport(survey: Survey, key: string, label: string, rows: readonly ResponseRow[]): GroupReport {
  if (rows.length < MIN_RESPONDENTS)
    return { key, label, respondents: rows.length, suppressed: true, categories: [], items: [], openAnswers: [] };
  const rated = survey.categories.filter((c) => c.rated);
  const ratedItems = survey.items.filter((i) => rated.some((c) => c.id === i.category));
  const categories = rated.map((c) =>
    categoryReport(
      c.id,
      c.label,
      survey.items.filter((i) => i.category === c.id),
      rows,
    ),
  );
  categories.push(categoryReport("all", "All categories", ratedItems, rows));
  return {
    key,
    label,
    respondents: rows.length,
    suppressed: false,
    categories,
    items: survey.items.map((item) => itemReport(item, rows)),
    // Sorted, so that the order says nothing about who wrote which, or when.
    openAnswers: survey.items
      .filter((i) => i.kind === "text")
      .map((i) => ({ itemId: i.id, texts: openTexts(i, rows).sort() })),
  };
}

/** The report: the "all" group first, then one per group of `groups` (a respondent may be in several). */
export function computeSurveyReport(
  survey: Survey,
  anonymous: boolean,
  rows: readonly ResponseRow[],
  groups: readonly GroupSpec[],
): SurveyReport {
  return {
    surveyId: survey.id,
    title: survey.title,
    anonymous,
    respondents: rows.length,
    groups: [
      groupReport(survey, "all", "All respondents", rows),
      ...groups.map((g) => groupReport(survey, g.key, g.label, rows.filter(g.members))),
    ],
  };
}
