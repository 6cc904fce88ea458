import { PlacementStatisticsSchema, type CriterionStatistics, type GroupStatistics } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { statisticsFixture } from "../fixtures/statistics-fixture.ts";
import { boxLayout, meetsTarget } from "./box-layout.ts";
import { mostMissed, mostMissedWords } from "./criteria-words.ts";
import { divergingSegments, likertCounts } from "./diverging-layout.ts";
import { histogramLayout } from "./histogram-layout.ts";
import { meansLayout } from "./means-layout.ts";
import { numberLayout } from "./number-layout.ts";
import { scatterLayout } from "./scatter-layout.ts";
import { rgbDistance, swatchOrder } from "./swatch-order.ts";

const reply = PlacementStatisticsSchema.parse(statisticsFixture());

describe("the diverging Likert bar", () => {
  it("puts disagreement left of the midpoint, agreement right, neutral split across it", () => {
    // 10 answers: 1 strongly disagree, 1 disagree, 2 neutral, 4 agree, 2 strongly agree.
    const s = divergingSegments([1, 1, 2, 4, 2]);
    expect(s.map((x) => [x.point, +x.start.toFixed(10), +x.width.toFixed(10)])).toEqual([
      [1, -0.3, 0.1],
      [2, -0.2, 0.1],
      [3, -0.1, 0.2],
      [4, 0.1, 0.4],
      [5, 0.5, 0.2],
    ]);
  });

  it("is all left when everyone disagrees, and empty without answers", () => {
    const s = divergingSegments([3, 0, 0, 0, 0]);
    expect(s[0]).toMatchObject({ start: -1, width: 1 });
    expect(s[4]).toMatchObject({ start: 0, width: 0 });
    expect(divergingSegments([0, 0, 0, 0, 0])).toEqual([]);
  });

  it("reads the report's counts by key, in scale order", () => {
    expect(
      likertCounts([
        { key: "5", count: 2 },
        { key: "1", count: 7 },
      ]),
    ).toEqual([7, 0, 0, 0, 2]);
  });
});

describe("the per-question means with error bars", () => {
  const group = (mean: number, sd: number, maxPoints = 100): GroupStatistics => ({
    ...reply.groups[0]!,
    questions: [
      { ...reply.groups[0]!.questions[0]!, maxPoints, meanPercent: mean, sdPopulation: (sd * maxPoints) / 100 },
    ],
  });

  it("draws ± one population SD in percent, cut at 100 and marked as cut", () => {
    // 200 px of plot for 0-100: 2 px per percent, 0 at y 210.
    const l = meansLayout([group(70, 45.83, 10)], { height: 220, top: 10, bottom: 10 });
    const p = l.points[0]!;
    expect(p.cy).toBeCloseTo(210 - 140);
    expect(p.yLow).toBeCloseTo(210 - 2 * 24.17);
    expect(p.yHigh).toBeCloseTo(10);
    expect([p.cutHigh, p.cutLow]).toEqual([true, false]);
    expect(p.sd).toBeCloseTo(45.83);
  });

  it("cuts at 0 too, and puts each group's point in its own slot of the question", () => {
    const l = meansLayout([group(10, 30), group(50, 0)], { height: 220, top: 10, bottom: 10 });
    expect(l.points[0]!.yLow).toBeCloseTo(210);
    expect(l.points[0]!.cutLow).toBe(true);
    expect(l.points[1]!.yLow).toBeCloseTo(l.points[1]!.cy);
    expect(l.points[0]!.cx).toBeLessThan(l.points[1]!.cx);
  });
});

describe("the score histogram", () => {
  it("scales bars to a shared maximum so groups compare", () => {
    const bins = [
      { from: 0, to: 50, count: 0 },
      { from: 50, to: 100, count: 5 },
    ];
    const l = histogramLayout(bins, { height: 120, top: 0, bottom: 20, maxCount: 10 });
    expect(l.bars.map((b) => b.height)).toEqual([0, 50]);
    expect(l.bars[1]!.label).toBe("50-100%");
  });
});

describe("the difficulty and discrimination scatter", () => {
  it("flags discriminative efficiency below 15% and lists questions it cannot place", () => {
    const base = reply.groups[0]!.questions[0]!;
    const qs = [
      { ...base, facility: 50, discrimination: 40, discriminativeEfficiency: 30, flags: [] },
      { ...base, facility: 90, discrimination: 10, discriminativeEfficiency: 14.9, flags: [] },
      { ...base, facility: 100, discrimination: null, discriminativeEfficiency: null, flags: [] },
    ];
    const l = scatterLayout(qs, { width: 144, left: 44, right: 0, height: 136, top: 10, bottom: 26 });
    expect(l.points.map((p) => [p.label, p.lowDe])).toEqual([
      ["Q1", false],
      ["Q2", true],
    ]);
    expect(l.notDrawn).toEqual(["Q3"]);
    // x: 100 px for 0-100%; y: 100 px for 0-100%.
    expect(l.points[0]!.cx).toBeCloseTo(94);
    expect(l.points[0]!.cy).toBeCloseTo(110 - 40);
  });
});

describe("the criterion pass rates", () => {
  const c = (label: string, n: number, full: number): CriterionStatistics => ({
    criterionId: label.toLowerCase().replace(/\W+/g, "-"),
    label,
    kind: "cutting-box",
    maxPoints: 30,
    n,
    full,
    partial: 0,
    meanPercent: null,
    passRate: n ? full / n : null,
  });

  it("says which criterion most students miss, in words", () => {
    const criteria = [c("Color like the reference", 50, 40), c("Cutting box encloses the eye", 50, 19)];
    expect(mostMissed(criteria)!.label).toBe("Cutting box encloses the eye");
    expect(mostMissedWords("Q18", criteria)).toBe(
      "62% miss “Cutting box encloses the eye” on Q18 (31 of 50 did not earn all of its points).",
    );
    expect(mostMissedWords("Q6", [c("A", 4, 4)])).toBe("Q6: every answer earned every criterion.");
    expect(mostMissedWords("Q8", [c("A", 0, 0)])).toBe("Q8: no scored answers yet.");
  });
});

describe("the parameter distributions", () => {
  it("shades the accepted range, an open end to the axis's edge, and counts the values inside", () => {
    const l = numberLayout([0, 0.4, 0.45, 1], 0.42, { min: 0.35, max: null }, { width: 120, left: 10, right: 10 });
    // Axis 0-1 over 100 px.
    expect(l.referenceX).toBeCloseTo(52);
    expect(l.accepted!.x0).toBeCloseTo(45);
    expect(l.accepted!.x1).toBeCloseTo(110);
    expect(l.inside).toBe(3);
    expect(l.bins.reduce((a, b) => a + b.count, 0)).toBe(4);
  });

  const box = (x: [number, number]) => ({ x, y: [0, 1] as [number, number], z: [0, 1] as [number, number] });
  const target = {
    box: { x: [0.4, 0.6] as [number, number], y: [0.4, 0.6] as [number, number], z: [0.4, 0.6] as [number, number] },
    mode: "enclose" as const,
  };

  it("tells a kept box that encloses the target from one that cuts into it, and the opposite for exclude", () => {
    expect(meetsTarget(box([0.3, 0.7]), target)).toBe(true);
    expect(meetsTarget(box([0.45, 0.7]), target)).toBe(false);
    expect(meetsTarget(box([0.45, 0.7]), { ...target, mode: "exclude" })).toBe(false);
    expect(meetsTarget(box([0.6, 0.9]), { ...target, mode: "exclude" })).toBe(true);
  });

  it("draws one interval per student per axis in the same row on every axis", () => {
    const l = boxLayout(
      {
        kind: "cutting-box",
        criterionId: null,
        label: "Cut",
        reference: box([0, 1]),
        target,
        values: [box([0.3, 0.7]), box([0.5, 0.9])],
      },
      { width: 332, gap: 16, top: 0 },
    );
    expect(l.meeting).toBe(1);
    expect(l.panels.map((p) => p.bars.length)).toEqual([2, 2, 2]);
    const [px] = l.panels;
    expect(px!.bars[1]).toMatchObject({ x1: 50, x2: 90, meets: false });
    expect(px!.target).toEqual({ x1: 40, x2: 60 });
    expect(l.panels[1]!.x0).toBe(116);
    expect(l.panels[1]!.bars[1]!.y).toBe(px!.bars[1]!.y);
  });

  it("orders swatches from the target's color outwards", () => {
    expect(rgbDistance("#000000", "#ffffff")).toBeCloseTo(1);
    expect(swatchOrder(["#ffffff", "#e0522e", "#e0602e"], "#e0522e").map((s) => s.color)).toEqual([
      "#e0522e",
      "#e0602e",
      "#ffffff",
    ]);
  });
});
