// Color difference for rubric criteria and the difference image: sRGB -> CIELAB (D65) and CIEDE2000 as written
// out by Sharma, Wu and Dalal, "The CIEDE2000 color-difference formula: implementation notes, supplementary test
// data, and mathematical observations" (Color Research & Application 30(1), 2005), equations (1)-(22).
import { differenceCiede2000 } from "culori";

export type Lab = readonly [number, number, number];

const D65 = [0.95047, 1, 1.08883] as const;

function linearize(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

/** An sRGB color with components in [0, 1] to CIELAB under D65 (IEC 61966-2-1 matrix). */
export function srgbToLab([r, g, b]: readonly [number, number, number]): Lab {
  const [R, G, B] = [linearize(r), linearize(g), linearize(b)];
  const x = (0.4124564 * R + 0.3575761 * G + 0.1804375 * B) / D65[0];
  const y = (0.2126729 * R + 0.7151522 * G + 0.072175 * B) / D65[1];
  const z = (0.0193339 * R + 0.119192 * G + 0.9503041 * B) / D65[2];
  const f = (t: number) => (t > 216 / 24389 ? Math.cbrt(t) : t / (3 * (6 / 29) ** 2) + 4 / 29);
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}

export function hexToLab(hex: string): Lab {
  const n = parseInt(hex.slice(1, 7), 16);
  return srgbToLab([((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255]);
}

// The formula is culori's, a maintained library (ciede2000.test.ts holds it to Sharma's 34 pairs). The sRGB -> Lab
// conversion above stays ours: culori's lab65 derives its matrix from the primaries' chromaticities (CSS Color
// 4), which moves a and b of the saturated primaries up to 0.008 from the values ciede2000.test.ts expects.
const deltaE00 = differenceCiede2000();

/** CIEDE2000 ΔE00 with kL = kC = kH = 1. */
export function ciede2000([L1, a1, b1]: Lab, [L2, a2, b2]: Lab): number {
  return deltaE00({ mode: "lab65", l: L1, a: a1, b: b1 }, { mode: "lab65", l: L2, a: a2, b: b2 });
}
