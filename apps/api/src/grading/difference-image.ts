// The difference heat map shown to a student beside an image score: the reference, dimmed to gray for context,
// under a ramp from yellow to red of each pixel's CIEDE2000 difference between the two renderings. Perceptual
// difference rather than per-channel error, so that what is marked is what a person would see as different.
import type { RgbaImage } from "@volumevisual/renderer/core";
import { ciede2000, srgbToLab } from "./ciede2000.ts";
import { coverageMask, type CoverageOptions } from "./similarity.ts";

export interface DifferenceImageOptions extends CoverageOptions {
  /** ΔE00 at which the ramp reaches red; larger differences look the same (default 30). */
  maxDeltaE?: number;
  /** ΔE00 below which a pixel is left unmarked (default 1, about one just-noticeable difference). */
  minDeltaE?: number;
}

export interface DifferenceImage extends RgbaImage {
  readonly pixels: Uint8ClampedArray;
}

// Context grays: the reference's background as a flat dark field whatever the question's background color, its
// object lighter than that field, so the silhouette reads and yellow stands out on both white and black questions.
const FIELD_GRAY = 40;
const OBJECT_GRAY_BASE = 90;
const OBJECT_GRAY_SCALE = 0.45;

function labAt(image: RgbaImage, i: number) {
  return srgbToLab([image.pixels[i * 4]! / 255, image.pixels[i * 4 + 1]! / 255, image.pixels[i * 4 + 2]! / 255]);
}

export function differenceImage(
  student: RgbaImage,
  reference: RgbaImage,
  { maxDeltaE = 30, minDeltaE = 1, ...coverage }: DifferenceImageOptions,
): DifferenceImage {
  const { width, height } = reference;
  if (student.width !== width || student.height !== height)
    throw new RangeError(`images differ in size: ${student.width}x${student.height} and ${width}x${height}`);
  const object = coverageMask(reference, coverage);
  const pixels = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const [r, g, b] = [0, 1, 2].map((c) => reference.pixels[i * 4 + c]!) as [number, number, number];
    const luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const gray = object[i] ? OBJECT_GRAY_BASE + OBJECT_GRAY_SCALE * luma : FIELD_GRAY;
    const same = [0, 1, 2].every((c) => student.pixels[i * 4 + c] === reference.pixels[i * 4 + c]);
    const dE = same ? 0 : ciede2000(labAt(student, i), labAt(reference, i));
    let out: [number, number, number] = [gray, gray, gray];
    if (dE >= minDeltaE) {
      // Yellow for a just-visible difference through orange to red at maxDeltaE; never fainter than 30% so a
      // small difference is still found at a glance.
      const t = Math.min(dE, maxDeltaE) / maxDeltaE;
      const alpha = Math.min(1, 0.3 + 1.4 * t);
      const ramp = [255, 230 * (1 - t), 0];
      out = out.map((v, c) => v * (1 - alpha) + ramp[c]! * alpha) as [number, number, number];
    }
    pixels.set([Math.round(out[0]), Math.round(out[1]), Math.round(out[2]), 255], i * 4);
  }
  return { width, height, pixels };
}
