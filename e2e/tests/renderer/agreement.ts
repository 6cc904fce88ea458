// How the image tests hold a WebGL image to its CPU reference: measured over the pixels either image covers
// (packages/renderer/src/image/coverage.ts), not over the mostly empty background, against limits set from what
// SwiftShader and the float64 reference actually reach (test-results/renderer/image-tests.json after a run).
import type { RenderParams } from "@volumevisual/quiz-schema";
import {
  compareCovered,
  coverageMask,
  type CoveredComparison,
  type RgbaImage,
  type Rgb,
} from "@volumevisual/renderer/core";

export interface Limits {
  /** Least SSIM over the windows that see a covered pixel. */
  ssimMin: number;
  /** Largest mean absolute error of a channel over the covered pixels, in 8-bit levels. */
  meanErrorMax: number;
  /** Largest error of any channel of any pixel, in 8-bit levels. */
  maxErrorMax: number;
  /** Most pixels off by more than rounding (OFF_LEVELS in some channel). */
  pixelsOffMax: number;
}

/** A pixel differs by more than rounding when some channel is this many levels off or more. */
export const OFF_LEVELS = 2;

export interface Agreement extends CoveredComparison {
  /** Pixels with some channel OFF_LEVELS or more off. */
  pixelsOff: number;
}

// Direct volume rendering differs by rounding only (the GPU composites in float32, the reference in float64, both
// round to 8 bits). Measured on the eight scenes: SSIM over the covered pixels >= 0.99994, mean error <= 0.025 levels
// (the half-float texture; 0 elsewhere), largest error 1 level, no pixel off by more.
export const DVR_LIMITS: Limits = { ssimMin: 0.9995, meanErrorMax: 0.1, maxErrorMax: 1, pixelsOffMax: 0 };

/** The background of `params` in 8-bit levels. */
export function background(params: RenderParams): Rgb {
  const n = parseInt(params.background.slice(1, 7), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

export function compareToReference(gpu: RgbaImage, cpu: RgbaImage, params: RenderParams): Agreement {
  let pixelsOff = 0;
  for (let i = 0; i < gpu.width * gpu.height; i++) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(gpu.pixels[i * 4 + c]! - cpu.pixels[i * 4 + c]!) >= OFF_LEVELS) {
        pixelsOff++;
        break;
      }
    }
  }
  return { ...compareCovered(gpu, cpu, { background: background(params) }), pixelsOff };
}

/** Each limit the comparison breaks, in words; empty when it holds all of them. */
export function brokenLimits(c: Agreement, limits: Limits): string[] {
  const broken: string[] = [];
  if (!(c.ssim >= limits.ssimMin)) broken.push(`SSIM over the covered pixels ${c.ssim.toFixed(5)} < ${limits.ssimMin}`);
  c.meanAbsError.forEach((e, channel) => {
    if (!(e <= limits.meanErrorMax))
      broken.push(`mean error of ${"RGB"[channel]} over the covered pixels ${e.toFixed(3)} > ${limits.meanErrorMax}`);
  });
  if (!(c.maxAbsError <= limits.maxErrorMax)) broken.push(`largest error ${c.maxAbsError} > ${limits.maxErrorMax}`);
  if (!(c.pixelsOff <= limits.pixelsOffMax))
    broken.push(`${c.pixelsOff} pixels off by ${OFF_LEVELS} levels or more > ${limits.pixelsOffMax}`);
  return broken;
}

/** How many different colors the pixels that cover the background show. */
export function coveredColors(image: RgbaImage, params: RenderParams): number {
  const mask = coverageMask(image, { background: background(params) });
  const colors = new Set<number>();
  mask.forEach((covered, i) => {
    if (covered) colors.add((image.pixels[i * 4]! << 16) | (image.pixels[i * 4 + 1]! << 8) | image.pixels[i * 4 + 2]!);
  });
  return colors.size;
}
