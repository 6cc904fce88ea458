// The whole statistics reply of a placement (PlacementStatisticsSchema): the counted rows (load-statistics-rows.ts),
// the grouping that splits them (analytics/groupings.ts), every group's figures (placement-statistics.ts) and the
// survey report split the same way (survey/report.ts).
import type { AttemptChoice, PlacementStatistics } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { badRequest } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { surveyReport, type SurveySplit } from "../survey/report.ts";
import { resolveGroupings } from "./groupings.ts";
import { loadStatisticsRows } from "./load-statistics-rows.ts";
import { groupStatistics } from "./placement-statistics.ts";

export const ALL_GROUP = { key: "all", label: "All students" } as const;

export async function placementStatistics(
  db: Db,
  placement: PlacementRow,
  query: { attempts: AttemptChoice; group?: string | undefined },
  now = new Date(),
): Promise<PlacementStatistics> {
  const ref = { id: placement.id, courseId: placement.courseId };
  // One read of the groupings serves both the picker's list and the split asked for.
  const [resolved, { quiz, rows }] = await Promise.all([
    resolveGroupings(db, ref),
    loadStatisticsRows(db, placement, query.attempts),
  ]);
  const groupings = resolved.map((g) => g.option);
  const grouping = query.group === undefined ? null : (resolved.find((g) => g.option.id === query.group) ?? null);
  if (query.group !== undefined && grouping === null)
    throw badRequest(
      `This placement has no grouping "${query.group}"; pick one of: ${groupings.map((g) => g.id).join(", ") || "(none yet)"}.`,
      "unknown_grouping",
    );
  const split: SurveySplit | null = !grouping
    ? null
    : grouping.option.kind === "survey"
      ? { kind: "item", itemId: grouping.option.id.slice("survey:".length) }
      : {
          kind: "users",
          groups: grouping.option.groups.map(({ key, label }) => ({ key, label })),
          groupsOf: grouping.groupsOf,
        };
  const survey = await surveyReport(db, placement.id, split);
  const groups = [groupStatistics(quiz.questions, rows, ALL_GROUP)];
  if (grouping)
    for (const g of grouping.option.groups) {
      const members = rows.filter((r) => grouping.groupsOf(r.userId).includes(g.key));
      groups.push(groupStatistics(quiz.questions, members, g));
    }
  return {
    placementId: placement.id,
    title: placement.title,
    quizTitle: quiz.title,
    generatedAt: now.toISOString(),
    attempts: query.attempts,
    grouping: grouping?.option ?? null,
    groupings,
    groups,
    survey,
  };
}
