import { readFileSync } from "node:fs";
import { compareImages, ssimChannel, type RgbaImage } from "@volumevisual/renderer/core";
import { describe, expect, it } from "vitest";
import { decodePng } from "../testing/png.ts";
import {
  COMPARE_SIZE,
  DEFAULT_COVERAGE_THRESHOLD,
  downsample,
  gradingSimilarity,
  imageSimilarity,
  type Rgb,
} from "./similarity.ts";

// Rendering-like PNG pairs and scikit-image's values for them, from scripts/ssim-reference.py (which says how
// each value is computed; the foreground scores there are weighted in numpy from scikit-image's SSIM maps).
interface Expected {
  coverageThreshold: number;
  pairs: {
    name: string;
    reference: string;
    student: string;
    background: Rgb;
    ssim: number;
    ssimPerChannel: [number, number, number];
    foreground: { score: number; coverage: number; referenceCovered: number; studentCovered: number };
  }[];
}
const FIXTURES = new URL("./fixtures/ssim/", import.meta.url);
const expected = JSON.parse(readFileSync(new URL("expected.json", FIXTURES), "utf8")) as Expected;
const images = new Map<string, RgbaImage>();
function fixture(name: string): RgbaImage {
  let image = images.get(name);
  if (!image) {
    const png = decodePng(readFileSync(new URL(name, FIXTURES)));
    image = { width: png.width, height: png.height, pixels: png.data };
    images.set(name, image);
  }
  return image;
}
const pair = (name: string) => {
  const p = expected.pairs.find((q) => q.name === name);
  if (!p) throw new Error(`no fixture pair ${name}`);
  return { ...p, referenceImage: fixture(p.reference), studentImage: fixture(p.student) };
};
const cases = expected.pairs.map((p) => [p.name, pair(p.name)] as const);

/** The agreement asked of our SSIM with scikit-image's. */
const TOLERANCE = 0.005;

describe("SSIM against scikit-image on fixtures/ssim", () => {
  it("uses the coverage threshold the expected values were computed with", () => {
    expect(expected.coverageThreshold).toBe(DEFAULT_COVERAGE_THRESHOLD);
    expect(cases.length).toBeGreaterThanOrEqual(10);
  });

  it.each(cases)("plain SSIM: %s", (_name, p) => {
    const ours = compareImages(p.studentImage, p.referenceImage);
    expect(Math.abs(ours.ssim - p.ssim)).toBeLessThan(TOLERANCE);
    for (let c = 0; c < 3; c++)
      expect(Math.abs(ours.ssimPerChannel[c]! - p.ssimPerChannel[c]!)).toBeLessThan(TOLERANCE);
  });

  it.each(cases)("foreground-weighted score: %s", (_name, p) => {
    const ours = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background });
    expect(Math.abs(ours.score - p.foreground.score)).toBeLessThan(TOLERANCE);
    expect(Math.abs(ours.plainSsim - p.ssim)).toBeLessThan(TOLERANCE);
    expect(ours.coverage).toBeCloseTo(p.foreground.coverage, 12);
    expect(ours.referenceCovered).toBeCloseTo(p.foreground.referenceCovered, 12);
    expect(ours.studentCovered).toBeCloseTo(p.foreground.studentCovered, 12);
  });

  // Negative controls: the same comparisons, deliberately wrong, must miss by more than the tolerance. A wrong
  // window cannot move the identical and the both-empty pairs (1 for any window), and hardly moves the pairs
  // that differ everywhere alike (noise, a recolor) or by a 1-pixel shift; it moves every other pair.
  it("misses scikit-image's SSIM with sigma 1 instead of 1.5", () => {
    const wrong = { radius: 5, sigma: 1 };
    const misses = cases.filter(([, p]) => {
      const channels = [0, 1, 2] as const;
      const ssim = channels.map((c) => ssimChannel(p.studentImage, p.referenceImage, c, wrong));
      return Math.abs((ssim[0]! + ssim[1]! + ssim[2]!) / 3 - p.ssim) > TOLERANCE;
    });
    expect(misses.map(([name]) => name)).toEqual([
      "white: rotated 4 degrees",
      "white: empty",
      "white: small wrong object",
      "black: blurred",
      "black: empty",
      "generic: distorted texture",
    ]);
  });

  it("misses the foreground scores when the background is taken wrong, so every window counts", () => {
    for (const name of ["white: rotated 4 degrees", "white: small wrong object", "black: blurred"]) {
      const p = pair(name);
      const wrong = imageSimilarity(p.studentImage, p.referenceImage, { background: [128, 128, 128] });
      expect(Math.abs(wrong.score - p.foreground.score)).toBeGreaterThan(TOLERANCE);
    }
  });
});

describe("imageSimilarity", () => {
  it("is 1 for identical images", () => {
    const p = pair("white: identical");
    const s = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background });
    expect(s).toMatchObject({ score: 1, plainSsim: 1 });
    expect(s.coverage).toBeGreaterThan(0.4);
  });

  it("is 1 for two empty images and counts no window", () => {
    const empty = fixture("empty-white.png");
    expect(imageSimilarity(empty, empty, { background: [255, 255, 255] })).toEqual({
      score: 1,
      plainSsim: 1,
      coverage: 0,
      studentCovered: 0,
      referenceCovered: 0,
    });
  });

  it.each(["white: empty", "black: empty"])("gives an empty image nothing where plain SSIM is high: %s", (name) => {
    const p = pair(name);
    const s = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background });
    expect(s.plainSsim).toBeGreaterThan(0.55);
    expect(s.score).toBe(0);
    expect(s.studentCovered).toBe(0);
  });

  it("scores low for a small object in the wrong place, through the windows, where plain SSIM is high", () => {
    const p = pair("white: small wrong object");
    const s = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background });
    expect(s.plainSsim).toBeGreaterThan(0.6);
    expect(s.score).toBeLessThan(0.3);
  });

  it("scores random noise low", () => {
    const p = pair("black: noise");
    expect(imageSimilarity(p.studentImage, p.referenceImage, { background: p.background }).score).toBeLessThan(0.05);
  });

  it.each(["white: shifted 1 px", "white: rotated 4 degrees", "black: recolored", "black: blurred"])(
    "scores a slightly changed copy high: %s",
    (name) => {
      const p = pair(name);
      expect(imageSimilarity(p.studentImage, p.referenceImage, { background: p.background }).score).toBeGreaterThan(
        0.8,
      );
    },
  );

  it.each(cases)("is symmetric in its arguments: %s", (_name, p) => {
    const ab = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background });
    const ba = imageSimilarity(p.referenceImage, p.studentImage, { background: p.background });
    expect(ba).toEqual({ ...ab, studentCovered: ab.referenceCovered, referenceCovered: ab.studentCovered });
  });

  it("refuses images of different sizes", () => {
    const small: RgbaImage = { width: 20, height: 20, pixels: new Uint8Array(1600) };
    expect(() => imageSimilarity(small, fixture("blob-white.png"), { background: [255, 255, 255] })).toThrow(
      /differ in size/,
    );
  });
});

describe("gradingSimilarity (at COMPARE_SIZE)", () => {
  it("averages blocks of pixels when it scales down", () => {
    const image: RgbaImage = {
      width: 4,
      height: 2,
      pixels: Uint8Array.from([
        0, 0, 0, 255, 8, 8, 8, 255, 100, 0, 0, 255, 100, 0, 0, 255, 4, 4, 4, 255, 12, 12, 12, 255, 100, 0, 0, 255, 100,
        0, 0, 255,
      ]),
    };
    expect(Array.from(downsample(image, 2).pixels)).toEqual([6, 6, 6, 255, 100, 0, 0, 255]);
    expect(downsample(image, 1)).toBe(image);
  });

  it("forgives a careful student's slip that SSIM at full size punishes, and still tells wrong from right", () => {
    const p = pair("white: rotated 4 degrees");
    const full = imageSimilarity(p.studentImage, p.referenceImage, { background: p.background }).score;
    const coarse = gradingSimilarity(p.studentImage, p.referenceImage, { background: p.background }).score;
    expect(COMPARE_SIZE).toBe(64);
    expect(coarse).toBeGreaterThan(full);
    expect(coarse).toBeGreaterThan(0.9);
    for (const wrong of ["white: small wrong object", "black: noise", "white: empty"]) {
      const q = pair(wrong);
      expect(
        gradingSimilarity(q.studentImage, q.referenceImage, { background: q.background }).score,
        wrong,
      ).toBeLessThan(0.4);
    }
  });
});
