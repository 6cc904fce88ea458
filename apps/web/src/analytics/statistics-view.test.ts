import { describe, expect, it } from "vitest";
import { matchRoute, statisticsPath } from "../router/routes.ts";
import { csvUrl } from "./statistics-api.ts";
import { parseView, viewQuery } from "./statistics-view.ts";

const id = "7f4c2d2e-9b1a-4c1e-8f00-1d2e3f4a5b6c";

describe("the statistics page's address", () => {
  it("is a staff route of its own", () => {
    expect(matchRoute(`/placements/${id}/statistics`)).toEqual({
      name: "placement-statistics",
      params: { placementId: id },
    });
    expect(statisticsPath(id, "?attempts=best")).toBe(`/placements/${id}/statistics?attempts=best`);
  });

  it("reads the view from the query, and writes it back so that a link reproduces it", () => {
    const view = parseView("?attempts=best&group=survey%3Avisualization-course");
    expect(view).toEqual({ attempts: "best", group: "survey:visualization-course" });
    expect(viewQuery(view)).toBe("attempts=best&group=survey%3Avisualization-course");
    expect(parseView(`?${viewQuery(view)}`)).toEqual(view);
  });

  it("leaves the defaults out and falls back to them on values it does not know", () => {
    expect(viewQuery({ attempts: "last", group: null })).toBe("");
    expect(parseView("?attempts=worst&group=nonsense")).toEqual({ attempts: "last", group: null });
    expect(parseView("?group=lms%3Aall")).toEqual({ attempts: "last", group: "lms:all" });
  });

  it("links each table's CSV with the view on screen", () => {
    expect(csvUrl(id, { attempts: "all", group: "tags" }, "types")).toBe(
      `/api/placements/${id}/statistics?attempts=all&group=tags&format=csv&table=types`,
    );
    expect(csvUrl(id, { attempts: "last", group: null }, "survey")).toBe(
      `/api/placements/${id}/statistics?format=csv&table=survey`,
    );
  });
});
