import { describe, expect, it } from "vitest";
import { backgroundCutoff, suggestTransferFunction, transferLevels } from "./suggest-transfer-function.ts";

/** Ten bins: a background peak in the first two, some tissue, a little bone at the top. */
const SCAN = [1000, 400, 10, 5, 60, 80, 40, 10, 30, 20];

describe("the background cutoff", () => {
  it("ends past the low peak where the counts fall under 2% of it", () => {
    expect(backgroundCutoff(SCAN)).toBe(0.3);
    expect(backgroundCutoff([100, 50, 1, 0, 0, 0, 0, 0, 0, 0])).toBe(0.3);
  });

  it("is 0.05 where the peak is not in the lower third (no background), and at most 0.6", () => {
    expect(backgroundCutoff([1, 1, 1, 1, 9, 1, 1, 1, 1, 1])).toBe(0.05);
    expect(backgroundCutoff([100, 90, 80, 70, 60, 50, 40, 30, 20, 10])).toBe(0.6);
    expect(backgroundCutoff([])).toBe(0.05);
  });
});

describe("the layers", () => {
  it("take the first representative above the background, and the middle one of those well above it", () => {
    // 0.1 is background, 0.31 too close to it, 0.99 the top of the range.
    expect(transferLevels(SCAN, [0.1, 0.9, 0.31, 0.4, 0.99, 0.7, 0.35])).toEqual({
      background: 0.3,
      outer: 0.35,
      inner: 0.9,
    });
  });

  it("fall back to a quarter and then half of what is left above the background without representatives", () => {
    expect(transferLevels(SCAN)).toEqual({ background: 0.3, outer: 0.475, inner: 0.7375 });
    expect(transferLevels(SCAN, [0.1])).toEqual(transferLevels(SCAN));
  });
});

describe("the suggested transfer function", () => {
  const levels = { background: 0.3, outer: 0.35, inner: 0.9 };

  it("is clear over the background, faint at the outer layer and opaque from the inner one", () => {
    expect(suggestTransferFunction(levels, "medical")).toEqual({
      colorNodes: [
        { value: 0, color: "#3a0c0c" },
        { value: 0.3, color: "#6b2414" },
        { value: 0.35, color: "#b5572c" },
        { value: 0.9, color: "#e0b070" },
        { value: 1, color: "#f7ecd8" },
      ],
      opacityNodes: [
        { value: 0, opacity: 0 },
        { value: 0.3, opacity: 0 },
        { value: 0.35, opacity: 0.015 },
        { value: 0.82, opacity: 0.02 },
        { value: 0.9, opacity: 0.3 },
        { value: 1, opacity: 0.5 },
      ],
    });
  });

  it("spreads cool to warm over the values above the background for other data", () => {
    expect(suggestTransferFunction(levels, "scientific").colorNodes).toEqual([
      { value: 0, color: "#3b4cc0" },
      { value: 0.3, color: "#3b4cc0" },
      { value: 0.44, color: "#7da0f9" },
      { value: 0.58, color: "#c9d7f0" },
      { value: 0.72, color: "#f6c6ad" },
      { value: 0.86, color: "#e7745b" },
      { value: 1, color: "#b40426" },
    ]);
  });

  it("keeps its opacity nodes increasing where layers meet (no background, outer next to inner)", () => {
    const nodes = suggestTransferFunction({ background: 0, outer: 0.5, inner: 0.55 }, "medical").opacityNodes;
    expect(nodes).toEqual([
      { value: 0, opacity: 0 },
      { value: 0.5, opacity: 0.015 },
      { value: 0.55, opacity: 0.3 },
      { value: 1, opacity: 0.5 },
    ]);
  });
});
