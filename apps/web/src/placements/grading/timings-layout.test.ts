import { describe, expect, it } from "vitest";
import { timingsLayout } from "./timings-layout.ts";

const t = (p50: number, p95: number, max = p95) => ({ p50, p95, max });

describe("the grading times plot", () => {
  const layout = timingsLayout(
    { total: t(4000, 9000, 30_000), wait: t(1000, 5000), render: t(2500, 3500), score: t(100, 300) },
    { width: 570, labelWidth: 170, right: 0 },
  );

  it("puts every phase on one axis from 0 to a round number above the largest p95", () => {
    expect(layout.rows.map((r) => r.key)).toEqual(["wait", "render", "score", "total"]);
    expect(layout.ticks[0]).toEqual({ x: 170, label: "0 ms" });
    expect(layout.ticks.at(-1)).toEqual({ x: 570, label: "10 s" });
    // 400 pixels for 10 s: 40 px per second.
    const total = layout.rows.find((r) => r.key === "total")!;
    expect(total.x0).toBe(170);
    expect(total.x50).toBeCloseTo(170 + 160);
    expect(total.x95).toBeCloseTo(170 + 360);
  });

  it("keeps the median bar inside the p95 bar and rows apart", () => {
    for (const r of layout.rows) expect(r.x50).toBeLessThanOrEqual(r.x95);
    const ys = layout.rows.map((r) => r.y);
    expect(new Set(ys).size).toBe(4);
    expect(layout.axisY).toBeGreaterThan(Math.max(...ys));
  });

  it("says the numbers, the longest included, in its text alternative", () => {
    expect(layout.summary).toContain("Total per answer: half within 4.0 s, 95% within 9.0 s, longest 30 s");
    expect(layout.rows[0]!.values).toBe("p50 1.0 s · p95 5.0 s");
  });

  it("draws an empty axis when everything took no time", () => {
    const zero = timingsLayout({ total: t(0, 0), wait: t(0, 0), render: t(0, 0), score: t(0, 0) });
    expect(zero.rows.every((r) => r.x95 === r.x0)).toBe(true);
    expect(zero.ticks.length).toBeGreaterThan(1);
  });
});
