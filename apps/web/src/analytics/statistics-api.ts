// The statistics page's calls to the API: the placement's statistics (apps/api routes/statistics.ts) for a view,
// the CSV download links of its tables, and the staff tags (routes/student-tags.ts). Replies are parsed with the
// shared schemas of packages/quiz-schema/src/api/statistics.ts.
import {
  PlacementStatisticsSchema,
  StudentTagsSchema,
  type StatisticsTable,
  type StudentTagInput,
} from "@volumevisual/quiz-schema";
import type { z } from "zod";
import { callJson } from "../lib/http/call-json.ts";
import { viewQuery, type StatisticsView } from "./statistics-view.ts";

const enc = encodeURIComponent;
const base = (placementId: string) => `/api/placements/${enc(placementId)}`;

export const fetchStatistics = (placementId: string, view: StatisticsView, signal?: AbortSignal) => {
  const query = viewQuery(view);
  return callJson(
    PlacementStatisticsSchema,
    "GET",
    `${base(placementId)}/statistics${query ? `?${query}` : ""}`,
    undefined,
    signal,
  );
};

/** The CSV of one table for the view on screen, so that the download is what the page shows. */
export function csvUrl(placementId: string, view: StatisticsView, table: StatisticsTable): string {
  const params = new URLSearchParams(viewQuery(view));
  params.set("format", "csv");
  params.set("table", table);
  return `${base(placementId)}/statistics?${params.toString()}`;
}

export const fetchStudentTags = (placementId: string, signal?: AbortSignal) =>
  callJson(StudentTagsSchema, "GET", `${base(placementId)}/student-tags`, undefined, signal);

const StudentTagRowSchema = StudentTagsSchema.shape.students.element;
export type StudentTagRow = z.output<typeof StudentTagRowSchema>;

export const saveStudentTags = (placementId: string, userId: string, input: StudentTagInput) =>
  callJson(StudentTagRowSchema, "PUT", `${base(placementId)}/student-tags/${enc(userId)}`, input);
