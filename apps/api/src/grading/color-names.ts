// A word for a rubric's target color in feedback ("ΔE 23 from the target orange"), so a student need not read hex:
// the nearest, by CIEDE2000, of a short list of everyday color names.
import { ciede2000, hexToLab, type Lab } from "./ciede2000.ts";

const NAMES: [string, string][] = [
  ["black", "#000000"],
  ["dark gray", "#404040"],
  ["gray", "#808080"],
  ["light gray", "#c0c0c0"],
  ["white", "#ffffff"],
  ["red", "#e02020"],
  ["dark red", "#8b0000"],
  ["orange-red", "#ff4500"],
  ["orange", "#ff8c00"],
  ["amber", "#ffbf00"],
  ["yellow", "#ffee00"],
  ["pale yellow", "#fff0a0"],
  ["lime green", "#80e020"],
  ["green", "#20a020"],
  ["dark green", "#0a5a0a"],
  ["teal", "#008080"],
  ["cyan", "#00e0e0"],
  ["light blue", "#80c0ff"],
  ["blue", "#2050e0"],
  ["navy", "#101060"],
  ["purple", "#8020a0"],
  ["magenta", "#e020e0"],
  ["pink", "#ff90c0"],
  ["dusty pink", "#d9a5a5"],
  ["brown", "#8b4513"],
  ["tan", "#d2b48c"],
  ["skin tone", "#e0ac8a"],
  ["beige", "#f0e0c0"],
];
const LABS: [string, Lab][] = NAMES.map(([name, hex]) => [name, hexToLab(hex)]);

/** The everyday name nearest to a #rrggbb color. */
export function colorName(hex: string): string {
  const lab = hexToLab(hex);
  let best = LABS[0]!;
  let bestDelta = Infinity;
  for (const entry of LABS) {
    const d = ciede2000(lab, entry[1]);
    if (d < bestDelta) [best, bestDelta] = [entry, d];
  }
  return best[0];
}
