// The survey report of a placement (SurveyReportSchema in packages/quiz-schema/src/api/statistics.ts) and the
// choice items a named survey offers as groupings of the quiz statistics. The figures are computed in
// survey-statistics.ts; docs/survey.md ("Reports", "Small groups", "Anonymity") says how and why.
import { SurveySchema, type SurveyAnswers, type SurveyReport } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { computeSurveyReport, type GroupSpec, type ResponseRow } from "./survey-statistics.ts";

export type SurveySplit =
  /** Split respondents by their answer to a choice item of the same survey (works for anonymous surveys too). */
  | { kind: "item"; itemId: string }
  /** Split by user (LMS groups, tags); an anonymous survey gives only the "all" group, as no response has a user. */
  | { kind: "users"; groups: { key: string; label: string }[]; groupsOf: (userId: string) => string[] };

/**
 * Group keys of an item split: the same as the quiz statistics' survey groupings (analytics/groupings.ts
 * `surveyOptionKey`, `NO_ANSWER`), so that a page can put a group's quiz figures beside its survey figures. Written
 * out here, not imported, as groupings.ts imports this file.
 */
export const surveyOptionGroupKey = (optionId: string) => `option:${encodeURIComponent(optionId)}`;
/** The group of respondents who left the split's choice item blank. */
export const NO_ANSWER_KEY = "no-answer";

async function loadSurvey(db: Db, placementId: string) {
  const row = await db.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
  if (!row) return null;
  return { row, survey: SurveySchema.parse(row.content) };
}

async function responseRows(db: Db, placementId: string): Promise<ResponseRow[]> {
  const rows = await db.surveyResponse.findMany({
    where: { resourceLinkId: placementId },
    select: { userId: true, answers: true },
  });
  return rows.map((r) => ({ userId: r.userId, answers: r.answers as SurveyAnswers }));
}

/**
 * The report of the placement's survey, or null when it has none. An `item` split naming an item that is not a
 * choice item of this survey, and any `users` split of an anonymous survey, give the "all" group only.
 */
export async function surveyReport(
  db: Db,
  placementId: string,
  split: SurveySplit | null,
): Promise<SurveyReport | null> {
  const loaded = await loadSurvey(db, placementId);
  if (!loaded) return null;
  const { row, survey } = loaded;
  const rows = await responseRows(db, placementId);
  let groups: GroupSpec[] = [];
  if (split?.kind === "item") {
    const item = survey.items.find((i) => i.id === split.itemId);
    if (item?.kind === "choice") {
      const ids = new Set(item.options.map((o) => o.id));
      groups = item.options.map((o) => ({
        key: surveyOptionGroupKey(o.id),
        label: o.text,
        members: (r) => r.answers[item.id] === o.id,
      }));
      const blank = (r: ResponseRow) => !ids.has(String(r.answers[item.id]));
      if (rows.some(blank)) groups.push({ key: NO_ANSWER_KEY, label: "No answer", members: blank });
    }
  } else if (split?.kind === "users" && !row.anonymous) {
    groups = split.groups.map((g) => ({
      key: g.key,
      label: g.label,
      members: (r) => r.userId !== null && split.groupsOf(r.userId).includes(g.key),
    }));
  }
  return computeSurveyReport(survey, row.anonymous, rows, groups);
}

/** Choice items of a NAMED survey usable as groupings of quiz statistics, with each user's answer. */
export async function surveyGroupingSources(
  db: Db,
  placementId: string,
): Promise<
  { itemId: string; label: string; options: { id: string; text: string }[]; answerOf: Map<string, string> }[]
> {
  const loaded = await loadSurvey(db, placementId);
  // An anonymous survey's answers belong to nobody, so they cannot group people.
  if (!loaded || loaded.row.anonymous) return [];
  const rows = await responseRows(db, placementId);
  return loaded.survey.items.flatMap((item) => {
    if (item.kind !== "choice") return [];
    const answerOf = new Map<string, string>();
    for (const r of rows) {
      const v = r.answers[item.id];
      if (r.userId !== null && typeof v === "string" && item.options.some((o) => o.id === v)) answerOf.set(r.userId, v);
    }
    return [{ itemId: item.id, label: item.text, options: item.options.map((o) => ({ ...o })), answerOf }];
  });
}
