// What a rendering covers (the pixels that differ from its background) and comparisons over those pixels only. A
// rendering is mostly background, and a measure averaged over the whole panel rewards the background it gets
// right: SSIM over a whole 96-pixel image passed a shader bug whose pixels were 56 levels off. The image tests
// (e2e/tests/renderer) and the grader's image similarity (apps/api/src/grading/similarity.ts) both measure here.
import { SSIM_WINDOW, ssimMap, type RgbaImage } from "./ssim.ts";

export type Rgb = readonly [number, number, number];

/** Levels (of 255) by which a pixel must differ from the background in some channel to cover it. */
export const DEFAULT_COVERAGE_THRESHOLD = 8;

export interface CoverageOptions {
  /** The background color, 8-bit levels. */
  background: Rgb;
  /** A pixel covers the background when some channel differs from it by more than this (default 8 levels). */
  threshold?: number;
}

/** 1 where a pixel covers the background, row-major. */
export function coverageMask(
  image: RgbaImage,
  { background, threshold = DEFAULT_COVERAGE_THRESHOLD }: CoverageOptions,
): Uint8Array {
  const n = image.width * image.height;
  const mask = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(image.pixels[i * 4 + c]! - background[c]!) > threshold) {
        mask[i] = 1;
        break;
      }
    }
  }
  return mask;
}

/** The fraction of a mask's pixels that are 1. */
export function maskFraction(mask: Uint8Array): number {
  let sum = 0;
  for (const v of mask) sum += v;
  return sum / mask.length;
}

/** 1 where either mask is 1. */
export function unionMask(a: Uint8Array, b: Uint8Array): Uint8Array {
  if (a.length !== b.length) throw new RangeError(`masks differ in size: ${a.length} and ${b.length}`);
  return a.map((v, i) => v | b[i]!);
}

export interface CoveredSsim {
  /** Mean SSIM (RGB channels averaged) over the counted windows; NaN when no window is counted. */
  ssim: number;
  /** Mean SSIM over every window, as scikit-image's structural_similarity reports it. */
  plainSsim: number;
  /** The fraction of the windows counted in `ssim`. */
  windows: number;
}

/**
 * SSIM averaged over the windows whose footprint holds a pixel of `mask` (row-major, the images' size). A window's
 * SSIM depends on every pixel of its footprint, so a window is left out only when it sees none of the mask: this is
 * generous at the silhouette, where a missing or extra edge shows.
 */
export function coveredSsim(a: RgbaImage, b: RgbaImage, mask: Uint8Array, window = SSIM_WINDOW): CoveredSsim {
  const maps = ([0, 1, 2] as const).map((c) => ssimMap(a, b, c, window).values);
  const { width: w, height: h } = b;
  if (mask.length !== w * h) throw new RangeError(`the mask has ${mask.length} pixels, the images ${w * h}`);
  const side = 2 * window.radius + 1;
  const mw = w - side + 1;
  const mh = h - side + 1;
  // Footprint sums from a summed-area table of the mask.
  const sat = new Int32Array((w + 1) * (h + 1));
  for (let y = 0; y < h; y++) {
    let row = 0;
    for (let x = 0; x < w; x++) {
      row += mask[y * w + x]!;
      sat[(y + 1) * (w + 1) + x + 1] = sat[y * (w + 1) + x + 1]! + row;
    }
  }
  const at = (x: number, y: number) => sat[y * (w + 1) + x]!;
  let all = 0;
  let counted = 0;
  let sum = 0;
  for (let y = 0; y < mh; y++) {
    for (let x = 0; x < mw; x++) {
      const i = y * mw + x;
      const s = (maps[0]![i]! + maps[1]![i]! + maps[2]![i]!) / 3;
      all += s;
      if (at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y) > 0) {
        counted++;
        sum += s;
      }
    }
  }
  return { ssim: counted > 0 ? sum / counted : NaN, plainSsim: all / (mw * mh), windows: counted / (mw * mh) };
}

export interface CoveredComparison {
  /** SSIM over the windows that see a pixel either image covers (coveredSsim); NaN when neither covers any. */
  ssim: number;
  /** Mean absolute difference per channel over the pixels either image covers, in 8-bit levels (0 if none). */
  meanAbsError: [number, number, number];
  /** Largest difference of any channel of any pixel, covered or not, in 8-bit levels. */
  maxAbsError: number;
  /** The fraction of the pixels that `a` covers, that `b` covers, and that either covers. */
  covered: { a: number; b: number; either: number };
}

/** Compares two renderings of the same size and background over what either of them shows. */
export function compareCovered(a: RgbaImage, b: RgbaImage, options: CoverageOptions): CoveredComparison {
  if (a.width !== b.width || a.height !== b.height)
    throw new RangeError(`images differ in size: ${a.width}x${a.height} and ${b.width}x${b.height}`);
  const maskA = coverageMask(a, options);
  const maskB = coverageMask(b, options);
  const either = unionMask(maskA, maskB);
  const mae: [number, number, number] = [0, 0, 0];
  let max = 0;
  let n = 0;
  for (let i = 0; i < either.length; i++) {
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.pixels[i * 4 + c]! - b.pixels[i * 4 + c]!);
      if (d > max) max = d;
      if (either[i]) mae[c as 0 | 1 | 2] += d;
    }
    n += either[i]!;
  }
  return {
    ssim: coveredSsim(a, b, either).ssim,
    meanAbsError: n > 0 ? [mae[0] / n, mae[1] / n, mae[2] / n] : [0, 0, 0],
    maxAbsError: max,
    covered: { a: maskFraction(maskA), b: maskFraction(maskB), either: maskFraction(either) },
  };
}
