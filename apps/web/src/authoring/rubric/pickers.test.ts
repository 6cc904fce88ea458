// The rubric editor's "take from ..." computations, against answers worked out by hand: which volume axis a view
// rotation turns toward the viewer or up, the transfer function's color at a value, the box and kept fraction of a
// cut, and a range around a value.
import { describe, expect, it } from "vitest";
import type { Cutting, TransferFunction } from "@volumevisual/quiz-schema";
import {
  axisAngle,
  axisPointing,
  boxFromCutting,
  keptFraction,
  opacityStatistic,
  rangeAround,
  screenOf,
  suggestedMaxKept,
  tfColorAt,
} from "./pickers.ts";

const s = Math.SQRT1_2;
const IDENTITY: [number, number, number, number] = [0, 0, 0, 1];
/** 90 degrees about +x: +y goes to +z (toward the viewer), +z to -y. */
const X90: [number, number, number, number] = [s, 0, 0, s];
/** 90 degrees about +y: +x goes to -z (away from the viewer), +z to +x. */
const Y90: [number, number, number, number] = [0, s, 0, s];
/** 30 degrees about +z (the viewing axis): +y leans 30 degrees to the left. */
const Z30: [number, number, number, number] = [0, 0, Math.sin(Math.PI / 12), Math.cos(Math.PI / 12)];

describe("the current view direction", () => {
  it("finds the volume axis that points in a screen direction", () => {
    expect(axisPointing(IDENTITY, "up")).toEqual({ volumeAxis: "+y", angleDeg: 0 });
    expect(axisPointing(IDENTITY, "toward-viewer")).toEqual({ volumeAxis: "+z", angleDeg: 0 });
    expect(axisPointing(X90, "up").volumeAxis).toBe("-z");
    expect(axisPointing(X90, "toward-viewer").volumeAxis).toBe("+y");
    expect(axisPointing(X90, "down").volumeAxis).toBe("+z");
    expect(axisPointing(Y90, "toward-viewer").volumeAxis).toBe("-x");
    expect(axisPointing(Y90, "right").volumeAxis).toBe("+z");
    expect(axisPointing(Y90, "up").volumeAxis).toBe("+y");
  });

  it("says how far off the nearest axis is, in the grader's degrees", () => {
    const up = axisPointing(Z30, "up");
    expect(up.volumeAxis).toBe("+y");
    expect(up.angleDeg).toBeCloseTo(30, 9);
    // +x turns 30 degrees up, so -x points 30 degrees below "left"; +y is 60 degrees from it.
    const left = axisPointing(Z30, "left");
    expect(left.volumeAxis).toBe("-x");
    expect(left.angleDeg).toBeCloseTo(30, 9);
    expect(axisAngle(Z30, "+y", "left")).toBeCloseTo(60, 9);
    expect(axisAngle(X90, "+y", "up")).toBeCloseTo(90, 9);
    expect(axisAngle(X90, "-z", "up")).toBeCloseTo(0, 6);
  });

  it("reads the shipped head question's views as its rubric does", () => {
    // quizzes/volumevisual-paper.yaml, q8: the start turns the head upside down (90 degrees about X), the reference
    // (180 degrees about (0, 1, 1)) shows it upright; its criterion wants +z up.
    const start: [number, number, number, number] = [0.7071, 0, 0, 0.7071];
    const reference: [number, number, number, number] = [0, 0.7071, 0.7071, 0];
    expect(axisPointing(reference, "up")).toEqual({ volumeAxis: "+z", angleDeg: expect.closeTo(0, 2) as number });
    expect(axisPointing(reference, "toward-viewer").volumeAxis).toBe("+y");
    expect(axisPointing(start, "up").volumeAxis).toBe("-z");
    expect(axisAngle(start, "+z", "up")).toBeCloseTo(180, 2);
  });

  it("finds the screen direction a volume axis points in", () => {
    expect(screenOf(IDENTITY, "+x")).toEqual({ screen: "right", angleDeg: 0 });
    expect(screenOf(X90, "+z").screen).toBe("down");
    expect(screenOf(Y90, "+x").screen).toBe("away-from-viewer");
    expect(screenOf(Z30, "-x").screen).toBe("left");
    expect(screenOf(Z30, "-x").angleDeg).toBeCloseTo(30, 9);
  });
});

const tf = (colorNodes: TransferFunction["colorNodes"]): TransferFunction => ({
  colorNodes,
  opacityNodes: [
    { value: 0, opacity: 0 },
    { value: 0.5, opacity: 0.8 },
    { value: 1, opacity: 0.2 },
  ],
});

describe("the transfer function's color at a value", () => {
  it("interpolates between color nodes the way the renderer does", () => {
    const grey = tf([
      { value: 0, color: "#000000" },
      { value: 1, color: "#ffffff" },
    ]);
    expect(tfColorAt(grey, 0.5)).toBe("#808080");
    expect(tfColorAt(grey, 0.25)).toBe("#404040");
    const redBlue = tf([
      { value: 0.25, color: "#ff0000" },
      { value: 0.75, color: "#0000ff" },
    ]);
    expect(tfColorAt(redBlue, 0.5)).toBe("#800080");
    expect(tfColorAt(redBlue, 0.625)).toBe("#4000bf");
  });

  it("is the end node's color beyond the first and last node", () => {
    const nodes = tf([
      { value: 0.3, color: "#ff8c1a" },
      { value: 0.7, color: "#1e90ff" },
    ]);
    expect(tfColorAt(nodes, 0)).toBe("#ff8c1a");
    expect(tfColorAt(nodes, 1)).toBe("#1e90ff");
  });

  it("measures opacity over a range as the grader does", () => {
    const t = tf([{ value: 0, color: "#ffffff" }]);
    expect(opacityStatistic(t, 0.25, 0.75, "max")).toBe(0.8);
    expect(opacityStatistic(t, 0.25, 0.75, "min")).toBeCloseTo(0.4, 12);
    // Trapezoids: (0.4 + 0.8) / 2 * 0.25 + (0.8 + 0.5) / 2 * 0.25, over 0.5.
    expect(opacityStatistic(t, 0.25, 0.75, "mean")).toBeCloseTo(0.625, 12);
  });
});

describe("the cutting box from the workspace's cutting planes", () => {
  it("takes the kept part per axis, rounded to thousandths", () => {
    expect(boxFromCutting({ x: [0, 1], y: [0.2, 0.8], z: [0.123456, 0.62] })).toEqual({
      x: [0, 1],
      y: [0.2, 0.8],
      z: [0.123, 0.62],
    });
  });

  it("measures the kept fraction and suggests a maximum with a margin", () => {
    const c: Cutting = { x: [0, 1], y: [0.2, 0.8], z: [0.38, 0.62] };
    expect(keptFraction(c)).toBeCloseTo(0.144, 12);
    expect(suggestedMaxKept(c)).toBe(0.25);
    expect(suggestedMaxKept({ x: [0, 1], y: [0, 1], z: [0, 1] })).toBe(1);
    expect(suggestedMaxKept({ x: [0, 0.5], y: [0, 1], z: [0, 1] })).toBe(0.6);
  });
});

describe("a range around a value", () => {
  it("is value ± tolerance, rounded, with an optional floor", () => {
    expect(rangeAround(0.7, 0.1)).toEqual({ min: 0.6, max: 0.8 });
    expect(rangeAround(1.2, -0.25)).toEqual({ min: 0.95, max: 1.45 });
    expect(rangeAround(0.05, 0.1, 0.01)).toEqual({ min: 0.01, max: 0.15 });
  });
});
