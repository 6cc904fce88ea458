// Image similarity for the `image-ssim` criterion: SSIM (packages/renderer/src/image/ssim.ts) averaged only over
// the windows that see the object. A rendering is mostly background, and SSIM over the whole panel rewards an
// empty image for the background it gets right. similarity.test.ts holds this to scikit-image's SSIM maps on the
// PNGs in fixtures/ssim/ (scripts/ssim-reference.py computes the expected values independently).
import {
  coverageMask,
  coveredSsim,
  maskFraction,
  unionMask,
  type CoverageOptions,
  type RgbaImage,
} from "@volumevisual/renderer/core";

// What covers the background is decided where the renderer's image tests decide it (packages/renderer/src/image/
// coverage.ts), so a grade and an image test count the same pixels.
export { DEFAULT_COVERAGE_THRESHOLD, coverageMask, type CoverageOptions, type Rgb } from "@volumevisual/renderer/core";

export interface ImageSimilarityResult {
  /**
   * Mean SSIM over the counted windows, RGB channels averaged. 1 when neither image covers anything (two
   * identical backgrounds); 0 when only one does (an object against nothing at all).
   */
  score: number;
  /** Mean SSIM over every window, as scikit-image's structural_similarity reports it. */
  plainSsim: number;
  /** The fraction of the windows counted in `score`. */
  coverage: number;
  /** The fraction of pixels that cover the background, in each image. */
  studentCovered: number;
  referenceCovered: number;
}

export function imageSimilarity(
  student: RgbaImage,
  reference: RgbaImage,
  options: CoverageOptions,
): ImageSimilarityResult {
  const studentMask = coverageMask(student, options);
  const referenceMask = coverageMask(reference, options);
  // A window counts when any pixel of its footprint is covered in either image (coveredSsim): it is left out only
  // when it sees background alone in both images, where SSIM says nothing about the object.
  const { ssim, plainSsim, windows } = coveredSsim(student, reference, unionMask(studentMask, referenceMask));
  const studentCovered = maskFraction(studentMask);
  const referenceCovered = maskFraction(referenceMask);
  // Only one image covering anything scores 0 outright: SSIM's luminance term saturates near white and its
  // structure term stays high where the other image has little contrast, so by its windows alone an empty image
  // scores 0.89 against a flat light-gray disc on white.
  const score =
    studentCovered === 0 && referenceCovered === 0 ? 1 : studentCovered === 0 || referenceCovered === 0 ? 0 : ssim;
  return { score, plainSsim, coverage: windows, studentCovered, referenceCovered };
}

/**
 * The side, in pixels, at which the grader compares renders. SSIM's 11-pixel windows at the render size (256)
 * punish the slips of a careful student: a view turned 3 degrees moves the silhouette of a 256-pixel bonsai by
 * about 5 pixels and drops its SSIM to 0.45. Averaged down to 64 pixels the same slip moves it by about one pixel
 * (SSIM 0.9), while a wrong transfer function, a fogged volume or a random view still scores low (validity suite,
 * grading/validity.int.test.ts). A fixed comparison size also makes the score independent of GRADER_RENDER_SIZE.
 */
export const COMPARE_SIZE = 64;

/** Averages `factor` x `factor` blocks of pixels (a box filter), dropping any remainder at the edges. */
export function downsample(image: RgbaImage, factor: number): RgbaImage {
  if (factor <= 1) return image;
  const w = Math.floor(image.width / factor);
  const h = Math.floor(image.height / factor);
  const out = new Uint8ClampedArray(w * h * 4);
  const area = factor * factor;
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++)
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (let j = 0; j < factor; j++) {
          const row = ((y * factor + j) * image.width + x * factor) * 4 + c;
          for (let i = 0; i < factor; i++) sum += image.pixels[row + i * 4]!;
        }
        out[(y * w + x) * 4 + c] = Math.round(sum / area);
      }
  return { width: w, height: h, pixels: out };
}

/** The `image-ssim` criterion's measure: `imageSimilarity` of the two renders averaged down to COMPARE_SIZE. */
export function gradingSimilarity(
  student: RgbaImage,
  reference: RgbaImage,
  options: CoverageOptions,
): ImageSimilarityResult {
  const factor = Math.max(1, Math.floor(reference.width / COMPARE_SIZE));
  return imageSimilarity(downsample(student, factor), downsample(reference, factor), options);
}
