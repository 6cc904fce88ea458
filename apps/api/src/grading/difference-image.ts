// The difference heat map shown to a student beside an image score: the reference, dimmed to gray for context,
// under a ramp from yellow to red of each pixel's CIEDE2000 difference between the two renderings. Perceptual
// difference rather than per-channel error, so that what is marked is what a person would see as different.
import type { RgbaImage } from "@volumevisual/renderer/core";
import { ciede2000, srgbToLab, type Lab } from "./ciede2000.ts";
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

/** CIELAB of a packed 0xRRGGBB color, cached: renders repeat colors (backgrounds, flat areas) a great deal. */
function labCache(): (rgb: number) => Lab {
  const cache = new Map<number, Lab>();
  return (rgb) => {
    let lab = cache.get(rgb);
    if (!lab) {
      lab = srgbToLab([((rgb >> 16) & 255) / 255, ((rgb >> 8) & 255) / 255, (rgb & 255) / 255]);
      cache.set(rgb, lab);
    }
    return lab;
  };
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
  const lab = labCache();
  const s = student.pixels;
  const r = reference.pixels;
  const pixels = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const o = i * 4;
    const gray = object[i]
      ? OBJECT_GRAY_BASE + OBJECT_GRAY_SCALE * (0.2126 * r[o]! + 0.7152 * r[o + 1]! + 0.0722 * r[o + 2]!)
      : FIELD_GRAY;
    const sRgb = (s[o]! << 16) | (s[o + 1]! << 8) | s[o + 2]!;
    const rRgb = (r[o]! << 16) | (r[o + 1]! << 8) | r[o + 2]!;
    const dE = sRgb === rRgb ? 0 : ciede2000(lab(sRgb), lab(rRgb));
    let [red, green, blue] = [gray, gray, gray];
    if (dE >= minDeltaE) {
      // Yellow for a just-visible difference through orange to red at maxDeltaE; never fainter than 30% so a
      // small difference is still found at a glance.
      const t = Math.min(dE, maxDeltaE) / maxDeltaE;
      const alpha = Math.min(1, 0.3 + 1.4 * t);
      red = gray * (1 - alpha) + 255 * alpha;
      green = gray * (1 - alpha) + 230 * (1 - t) * alpha;
      blue = gray * (1 - alpha);
    }
    pixels[o] = Math.round(red);
    pixels[o + 1] = Math.round(green);
    pixels[o + 2] = Math.round(blue);
    pixels[o + 3] = 255;
  }
  return { width, height, pixels };
}
