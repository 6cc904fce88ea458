import { describe, expect, it } from "vitest";
import { compareCovered, coverageMask, coveredSsim, maskFraction, unionMask } from "./coverage.ts";
import { compareImages, ssimMap, type RgbaImage } from "./ssim.ts";

/** A 20 x 20 black image with a gray square of `level` at [x0, x0 + 4) x [4, 8). */
function square(level: number, x0 = 4): RgbaImage {
  const pixels = new Uint8ClampedArray(20 * 20 * 4);
  for (let i = 0; i < 400; i++) pixels[i * 4 + 3] = 255;
  for (let y = 4; y < 8; y++)
    for (let x = x0; x < x0 + 4; x++) pixels.fill(level, (y * 20 + x) * 4, (y * 20 + x) * 4 + 3);
  return { width: 20, height: 20, pixels };
}
const black = { background: [0, 0, 0] as const };

describe("coverage", () => {
  it("marks the pixels that differ from the background by more than the threshold", () => {
    const mask = coverageMask(square(9), black);
    expect(maskFraction(mask)).toBe(16 / 400);
    expect(maskFraction(coverageMask(square(8), black))).toBe(0);
    expect(maskFraction(coverageMask(square(3), { ...black, threshold: 2 }))).toBe(16 / 400);
    expect(maskFraction(unionMask(mask, coverageMask(square(9, 6), black)))).toBe(24 / 400);
  });

  it("averages the error over what either image covers, not over the background", () => {
    // 16 pixels 2 levels apart: 2 over the covered pixels, 2 * 16 / 400 = 0.08 over the whole image.
    const c = compareCovered(square(100), square(102), black);
    expect(c.meanAbsError).toEqual([2, 2, 2]);
    expect(compareImages(square(100), square(102)).meanAbsError).toEqual(
      [0.08, 0.08, 0.08].map((e): unknown => expect.closeTo(e, 12)),
    );
    expect(c.maxAbsError).toBe(2);
    expect(c.covered).toEqual({ a: 0.04, b: 0.04, either: 0.04 });
    // Shifted by two pixels: 24 pixels covered by either, 16 of them 100 levels off.
    const shifted = compareCovered(square(100), square(100, 6), black);
    expect(shifted.meanAbsError).toEqual([(16 * 100) / 24, (16 * 100) / 24, (16 * 100) / 24]);
    expect(shifted.covered.either).toBe(24 / 400);
  });

  it("counts a background pixel's error in the largest error", () => {
    const b = square(100);
    (b.pixels as Uint8ClampedArray)[(19 * 20 + 19) * 4] = 5;
    const c = compareCovered(square(100), b, black);
    expect(c.maxAbsError).toBe(5);
    expect(c.meanAbsError).toEqual([0, 0, 0]);
  });

  it("averages SSIM over the windows whose footprint sees a covered pixel", () => {
    const a = square(100);
    const b = square(140);
    const mask = coverageMask(a, black);
    const s = coveredSsim(a, b, mask);
    // Windows (11 x 11) centered on image pixels 5..14: those whose footprint reaches the square [4, 8) x [4, 8)
    // have x - 5 <= 7 and x + 5 >= 4, so map columns and rows 0..7 of 10: 64 of 100 windows.
    expect(s.windows).toBeCloseTo(0.64, 12);
    const map = ssimMap(a, b, 0).values;
    let sum = 0;
    for (let y = 0; y < 8; y++) for (let x = 0; x < 8; x++) sum += map[y * 10 + x]!;
    expect(s.ssim).toBeCloseTo(sum / 64, 12);
    expect(s.ssim).toBeLessThan(s.plainSsim);
    expect(Number.isNaN(coveredSsim(a, a, new Uint8Array(400)).ssim)).toBe(true);
  });
});
