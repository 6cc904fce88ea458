// The overview's filters, as a pure function of the rows: students with an answer that needs review, with one the
// grader failed on, and released or not (a row's attempt released as a whole). Students without a submitted
// attempt show only when no filter asks for cells or release.
import type { OverviewStudent } from "@volumevisual/quiz-schema";

export interface OverviewFilter {
  needsReview: boolean;
  failed: boolean;
  release: "all" | "released" | "not_released";
}

export const NO_FILTER: OverviewFilter = { needsReview: false, failed: false, release: "all" };

export function filterStudents(students: readonly OverviewStudent[], f: OverviewFilter): OverviewStudent[] {
  return students.filter((s) => {
    if (f.needsReview && !s.cells.some((c) => c.state === "needs_review")) return false;
    if (f.failed && !s.cells.some((c) => c.state === "failed")) return false;
    if (f.release === "released" && !s.attempt?.releasedAt) return false;
    if (f.release === "not_released" && (!s.attempt || s.attempt.releasedAt)) return false;
    return true;
  });
}
