// Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004, "Image quality assessment: from error visibility
// to structural similarity"): an 11x11 Gaussian window with sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255, over the
// windows that fit inside the image ("valid"), per color channel. ssim.test.ts checks it against scikit-image's
// structural_similarity(gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255) on
// grids made in code; apps/api/src/grading/similarity.test.ts does on rendering-like PNGs, with values that
// scripts/ssim-reference.py computes (the fixtures live in the app, which may import this package, not back).

export interface RgbaImage {
  readonly width: number;
  readonly height: number;
  /** RGBA, 8 bits a channel, rows from the top. */
  readonly pixels: ArrayLike<number>;
}

/** The Gaussian window: weights exp(-d^2 / (2 sigma^2)) over -radius..radius on each axis, normalized. */
export interface SsimWindow {
  readonly radius: number;
  readonly sigma: number;
}

/** Wang et al.'s window, and scikit-image's with gaussian_weights=True, sigma=1.5 (truncate 3.5: radius 5). */
export const SSIM_WINDOW: SsimWindow = { radius: 5, sigma: 1.5 };

const C1 = (0.01 * 255) ** 2;
const C2 = (0.03 * 255) ** 2;

function gaussianKernel({ radius, sigma }: SsimWindow): Float64Array {
  if (!Number.isInteger(radius) || radius < 1 || !(sigma > 0))
    throw new RangeError(`bad SSIM window: radius ${radius}, sigma ${sigma}`);
  const k = Array.from({ length: 2 * radius + 1 }, (_, i) => Math.exp(-((i - radius) ** 2) / (2 * sigma * sigma)));
  const sum = k.reduce((a, b) => a + b, 0);
  return Float64Array.from(k, (v) => v / sum);
}

/** Separable filter over the valid region: (w - 2r) x (h - 2r) values. */
function blur(src: Float64Array, w: number, h: number, kernel: Float64Array): Float64Array {
  const r = (kernel.length - 1) / 2;
  const ow = w - 2 * r;
  const oh = h - 2 * r;
  const tmp = new Float64Array(ow * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < ow; x++) {
      let s = 0;
      for (let k = 0; k <= 2 * r; k++) s += kernel[k]! * src[y * w + x + k]!;
      tmp[y * ow + x] = s;
    }
  }
  const out = new Float64Array(ow * oh);
  for (let y = 0; y < oh; y++) {
    for (let x = 0; x < ow; x++) {
      let s = 0;
      for (let k = 0; k <= 2 * r; k++) s += kernel[k]! * tmp[(y + k) * ow + x]!;
      out[y * ow + x] = s;
    }
  }
  return out;
}

/** SSIM per window, for the windows that fit inside the image. */
export interface SsimMap {
  /** width - 2 * radius of the image. */
  readonly width: number;
  /** height - 2 * radius of the image. */
  readonly height: number;
  readonly radius: number;
  /** Rows from the top; the value at (x, y) is the window centered on image pixel (x + radius, y + radius). */
  readonly values: Float64Array;
}

/** The SSIM map of one channel of two images of the same size. */
export function ssimMap(a: RgbaImage, b: RgbaImage, channel: 0 | 1 | 2 | 3, window = SSIM_WINDOW): SsimMap {
  const { width: w, height: h } = a;
  const { radius } = window;
  const side = 2 * radius + 1;
  if (b.width !== w || b.height !== h)
    throw new RangeError(`images differ in size: ${w}x${h} and ${b.width}x${b.height}`);
  const kernel = gaussianKernel(window);
  if (w < side || h < side) throw new RangeError(`SSIM needs images of at least ${side}x${side}, not ${w}x${h}`);
  const n = w * h;
  const x = new Float64Array(n);
  const y = new Float64Array(n);
  const xx = new Float64Array(n);
  const yy = new Float64Array(n);
  const xy = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const p = a.pixels[i * 4 + channel]!;
    const q = b.pixels[i * 4 + channel]!;
    x[i] = p;
    y[i] = q;
    xx[i] = p * p;
    yy[i] = q * q;
    xy[i] = p * q;
  }
  const [mx, my, sxx, syy, sxy] = [x, y, xx, yy, xy].map((c) => blur(c, w, h, kernel)) as [
    Float64Array,
    Float64Array,
    Float64Array,
    Float64Array,
    Float64Array,
  ];
  const values = new Float64Array(mx.length);
  for (let i = 0; i < mx.length; i++) {
    const ux = mx[i]!;
    const uy = my[i]!;
    const vx = sxx[i]! - ux * ux;
    const vy = syy[i]! - uy * uy;
    const cxy = sxy[i]! - ux * uy;
    values[i] = ((2 * ux * uy + C1) * (2 * cxy + C2)) / ((ux * ux + uy * uy + C1) * (vx + vy + C2));
  }
  return { width: w - 2 * radius, height: h - 2 * radius, radius, values };
}

/** Mean SSIM of one channel of two images of the same size. */
export function ssimChannel(a: RgbaImage, b: RgbaImage, channel: 0 | 1 | 2 | 3, window = SSIM_WINDOW): number {
  const { values } = ssimMap(a, b, channel, window);
  let sum = 0;
  for (const v of values) sum += v;
  return sum / values.length;
}

export interface ImageComparison {
  /** Mean SSIM over R, G and B. */
  ssim: number;
  ssimPerChannel: [number, number, number];
  /** Mean absolute difference per channel, in 8-bit levels (divide by 255 for a fraction). */
  meanAbsError: [number, number, number];
  /** Largest difference of any channel of any pixel, in 8-bit levels. */
  maxAbsError: number;
}

export function compareImages(a: RgbaImage, b: RgbaImage): ImageComparison {
  const per = [ssimChannel(a, b, 0), ssimChannel(a, b, 1), ssimChannel(a, b, 2)] as [number, number, number];
  const mae: [number, number, number] = [0, 0, 0];
  let max = 0;
  const n = a.width * a.height;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.pixels[i * 4 + c]! - b.pixels[i * 4 + c]!);
      mae[c as 0 | 1 | 2] += d;
      if (d > max) max = d;
    }
  }
  return {
    ssim: (per[0] + per[1] + per[2]) / 3,
    ssimPerChannel: per,
    meanAbsError: [mae[0] / n, mae[1] / n, mae[2] / n],
    maxAbsError: max,
  };
}
