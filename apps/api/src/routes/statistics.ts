// The statistics of a placement for its staff: every figure as JSON (PlacementStatisticsSchema), or one table of it
// as CSV (`format=csv&table=`), split by a grouping (`group=`). The handler writes the reply itself, as JSON or CSV
// by the query, so the declaration names both media types (api-route.ts BinaryBody.alternatives).
import { PlacementStatisticsSchema, StatisticsQuerySchema } from "@volumevisual/quiz-schema";
import { Router } from "express";
import { z } from "zod";
import type { AppContext } from "../context.ts";
import { statisticsCsv } from "../analytics/statistics-csv.ts";
import { placementStatistics } from "../analytics/statistics-report.ts";
import { defineRoute } from "../http/api-route.ts";
import { fileNamePart, placementFileStem, sendCsv } from "../http/csv-download.ts";
import { placementFor } from "../quiz/access.ts";

const STAFF = ["ta", "instructor"] as const;
const Placement = z.object({ placementId: z.uuid() });

export function statisticsRoutes(ctx: AppContext): Router {
  const router = Router();
  const db = () => ctx.db();

  defineRoute(ctx, router, {
    method: "get",
    path: "/placements/:placementId/statistics",
    tag: "statistics",
    summary: "Item and test statistics (Moodle's formulas), per option, criterion, parameter and type, and the survey",
    description:
      "Counts every final score, whoever gave it; `attempts` picks which attempt of a student counts (default " +
      "`last`). `group` splits every figure by a grouping (an unknown one is a 400 naming those there are). " +
      "`format=csv` downloads one table (`table`, default `questions`) instead, with a `group` column first. " +
      "The formulas and rules are in docs/statistics.md.",
    access: STAFF,
    params: Placement,
    query: StatisticsQuerySchema,
    responses: { 200: { binary: "application/json", schema: PlacementStatisticsSchema, alternatives: ["text/csv"] } },
    errors: [404],
    handler: async ({ auth, params, query, res }) => {
      const p = await placementFor(db(), auth, params.placementId);
      const stats = await placementStatistics(db(), p, query);
      // Students' scores: kept by no cache on the way.
      res.setHeader("Cache-Control", "private, no-store");
      if (query.format === "csv") {
        const group = query.group ? `-${fileNamePart(query.group, 40)}` : "";
        sendCsv(
          res,
          `${placementFileStem(p)}-statistics-${query.table}${group}.csv`,
          statisticsCsv(stats, query.table),
        );
      } else res.status(200).json(PlacementStatisticsSchema.parse(stats));
      return { status: 200 as const, body: undefined };
    },
  });
  return router;
}
