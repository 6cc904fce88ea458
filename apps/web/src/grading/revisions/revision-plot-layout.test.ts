import { describe, expect, it } from "vitest";
import { changeSize, PLOT, revisionPlotLayout } from "./revision-plot-layout.ts";

const change = (setting: string, detail = "") => ({ setting, label: setting, detail });
const at = (s: number) => new Date(Date.UTC(2026, 11, 16, 14, 0, s)).toISOString();

describe("revision plot layout", () => {
  it("measures a save by settings changed, or characters for text", () => {
    expect(changeSize({ changes: [change("a"), change("b"), change("c")] })).toBe(3);
    expect(changeSize({ changes: [change("text", "+120 characters (300 in all)")] })).toBe(120);
    expect(changeSize({ changes: [change("text", "-7 characters (3 in all)")] })).toBe(7);
    expect(changeSize({ changes: [] })).toBe(0);
  });

  it("places saves by time and the tallest stem at the top", () => {
    const l = revisionPlotLayout([
      { savedAt: at(0), changes: [change("a")] },
      { savedAt: at(30), changes: [] },
      { savedAt: at(60), changes: [change("a"), change("b"), change("c"), change("d")] },
    ]);
    expect(l.stems.map((s) => [Math.round(s.x), s.size])).toEqual([
      [PLOT.left, 1],
      [(PLOT.left + PLOT.width - PLOT.right) / 2, 0],
      [PLOT.width - PLOT.right, 4],
    ]);
    expect(l.stems[2]!.y).toBe(PLOT.top);
    expect(l.stems[1]!.y).toBe(l.baseY - 2);
    expect(l.summary).toBe("3 saves over 1 min; the largest change is save 3 (4).");
  });

  it("puts a single save in the middle", () => {
    const l = revisionPlotLayout([{ savedAt: at(5), changes: [change("a")] }]);
    expect(l.stems[0]!.x).toBe(PLOT.width / 2);
  });
});
