import type { OverviewCellState, OverviewStudent } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { filterStudents, NO_FILTER } from "./overview-filter.ts";

function student(name: string, states: OverviewCellState[], attempt: "none" | "released" | "held"): OverviewStudent {
  return {
    key: name,
    userId: null,
    name,
    alias: name,
    progress: attempt === "none" ? "not_started" : "submitted",
    attempt:
      attempt === "none"
        ? null
        : {
            id: "00000000-0000-4000-8000-000000000000",
            number: 1,
            submittedAt: null,
            releasedAt: attempt === "released" ? "2026-12-16T00:00:00.000Z" : null,
            score: null,
            maxScore: 100,
          },
    attempts: attempt === "none" ? 0 : 1,
    running: false,
    points: 0,
    cells: states.map((state, i) => ({ questionId: `q${i + 1}`, state, points: 0, maxPoints: 10, released: false })),
  };
}

const rows = [
  student("review", ["auto", "needs_review"], "held"),
  student("failed", ["failed", "grader"], "held"),
  student("done", ["staff", "auto"], "released"),
  student("never", [], "none"),
];
const names = (f: Parameters<typeof filterStudents>[1]) => filterStudents(rows, f).map((s) => s.name);

describe("filterStudents", () => {
  it("keeps everyone without a filter", () => {
    expect(names(NO_FILTER)).toEqual(["review", "failed", "done", "never"]);
  });
  it("keeps rows with a cell in the asked state", () => {
    expect(names({ ...NO_FILTER, needsReview: true })).toEqual(["review"]);
    expect(names({ ...NO_FILTER, failed: true })).toEqual(["failed"]);
    expect(names({ ...NO_FILTER, needsReview: true, failed: true })).toEqual([]);
  });
  it("splits released attempts from held ones, leaving out students without an attempt", () => {
    expect(names({ ...NO_FILTER, release: "released" })).toEqual(["done"]);
    expect(names({ ...NO_FILTER, release: "not_released" })).toEqual(["review", "failed"]);
  });
});
