import { describe, expect, it } from "vitest";
import { SSIM_WINDOW, compareImages, ssimChannel, ssimMap, type RgbaImage } from "./ssim.ts";

// Known values from scikit-image 0.26 on the same integer images (`python3 scripts/ssim-reference.py --grids`
// prints them again):
//   structural_similarity(a, b, gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255)
// with, on a 40 x 31 grid (x across, y down):
//   a  = (x*37 + y*91 + ((x*y) % 17) * 13) % 256
//   b1 = clip(a + ((x*7 + y*3) % 11) * 5 - 25, 0, 255)
//   b2 = floor(clip(255 - a * 0.5, 0, 255))
//   b3 = (x*5 + y*9) % 256
const W = 40;
const H = 31;
function image(f: (x: number, y: number) => number): RgbaImage {
  const pixels = new Uint8ClampedArray(W * H * 4);
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const v = f(x, y);
      pixels.set([v, v, v, 255], (y * W + x) * 4);
    }
  return { width: W, height: H, pixels };
}
const a0 = (x: number, y: number) => (x * 37 + y * 91 + ((x * y) % 17) * 13) % 256;
const a = image(a0);
const clip = (v: number) => Math.min(255, Math.max(0, v));
const CASES: [RgbaImage, number][] = [
  [image((x, y) => clip(a0(x, y) + ((x * 7 + y * 3) % 11) * 5 - 25)), 0.9779679475244698],
  [image((x, y) => Math.floor(clip(255 - a0(x, y) * 0.5))), -0.7183538441721125],
  [image((x, y) => (x * 5 + y * 9) % 256), 0.015109045811607906],
];

describe("SSIM", () => {
  it.each(CASES.map(([b, expected], i) => [`b${i + 1}`, b, expected] as const))(
    "matches scikit-image on %s",
    (_name, b, expected) => {
      expect(ssimChannel(a, b, 0)).toBeCloseTo(expected, 10);
    },
  );

  it("misses them by far more than that with sigma 1 instead of 1.5, so the comparison can fail", () => {
    for (const [b, expected] of CASES)
      expect(Math.abs(ssimChannel(a, b, 0, { radius: 5, sigma: 1 }) - expected)).toBeGreaterThan(1e-3);
  });

  it("maps one value per window that fits, whose mean is the SSIM", () => {
    const b = image((x, y) => (x * 5 + y * 9) % 256);
    const map = ssimMap(a, b, 0);
    expect([map.width, map.height, map.radius]).toEqual([W - 10, H - 10, SSIM_WINDOW.radius]);
    expect(map.values.length).toBe((W - 10) * (H - 10));
    expect(map.values.reduce((s, v) => s + v, 0) / map.values.length).toBeCloseTo(ssimChannel(a, b, 0), 14);
    expect(ssimMap(b, a, 0).values).toEqual(map.values);
  });

  it("is 1 for identical images and symmetric", () => {
    const b = image((x, y) => (x * 5 + y * 9) % 256);
    expect(ssimChannel(a, a, 1)).toBe(1);
    expect(ssimChannel(a, b, 2)).toBeCloseTo(ssimChannel(b, a, 2), 14);
  });

  it("reports mean and largest absolute errors per channel", () => {
    const b = image((x, y) => clip(a0(x, y) + (x % 2 === 0 ? 2 : 0)));
    const c = compareImages(a, b);
    expect(c.maxAbsError).toBe(2);
    expect(c.meanAbsError[0]).toBeGreaterThan(0.9);
    expect(c.meanAbsError[0]).toBeLessThanOrEqual(1);
    expect(c.ssimPerChannel[0]).toBe(c.ssimPerChannel[2]);
  });

  it("refuses images of different sizes or too small for its window", () => {
    expect(() => ssimChannel(a, { width: 10, height: 10, pixels: new Uint8Array(400) }, 0)).toThrow(/differ in size/);
    const tiny = { width: 10, height: 10, pixels: new Uint8Array(400) };
    expect(() => ssimChannel(tiny, tiny, 0)).toThrow(/at least 11x11/);
    expect(() => ssimChannel(a, a, 0, { radius: 2.5, sigma: 1 })).toThrow(/bad SSIM window/);
  });
});
