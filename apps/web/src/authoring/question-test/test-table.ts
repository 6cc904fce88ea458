// The question test panel's table, arranged: rows grouped by kind in the order the table shows them, the criteria
// that make its columns, and the words for a percent and a difference of points.
import type { QuestionTestRow, TestAnswerGroup } from "@volumevisual/quiz-schema";

export const GROUP_LABELS: Record<TestAnswerGroup, string> = {
  reference: "The reference",
  broken: "Each criterion broken alone",
  perturbed: "Small slips of a careful student",
  start: "Doing nothing (the starting state)",
  random: "Random settings of the enabled controls",
  past: "Students' answers",
};
const ORDER = Object.keys(GROUP_LABELS) as TestAnswerGroup[];

export interface RowGroup {
  group: TestAnswerGroup;
  label: string;
  rows: QuestionTestRow[];
}

/** The rows by group, in the table's order; groups without rows are left out. */
export function groupRows(rows: readonly QuestionTestRow[]): RowGroup[] {
  return ORDER.map((group) => ({
    group,
    label: GROUP_LABELS[group],
    rows: rows.filter((r) => r.group === group),
  })).filter((g) => g.rows.length > 0);
}

/** Every criterion any row was scored on, in the order they first appear. */
export function criterionColumns(rows: readonly QuestionTestRow[]): { id: string; maxPoints: number }[] {
  const seen = new Map<string, number>();
  for (const r of rows) for (const c of r.criteria) if (!seen.has(c.criterionId)) seen.set(c.criterionId, c.maxPoints);
  return [...seen].map(([id, maxPoints]) => ({ id, maxPoints }));
}

const trim = (v: number) => String(Math.round(v * 10) / 10);

export const percentText = (v: number) => `${trim(v)}%`;
export const pointsText = (v: number) => trim(v);

/** New minus current points, signed ("+5", "-20", "0"); "new" when the answer has no score yet. */
export function differenceText(points: number, current: number | null | undefined): string {
  if (current === null || current === undefined) return "new";
  const d = Math.round((points - current) * 10) / 10;
  return d > 0 ? `+${d}` : d < 0 ? `\u2212${-d}` : "0";
}
