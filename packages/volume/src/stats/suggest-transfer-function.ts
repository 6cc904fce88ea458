// The starting transfer function of a volume nobody has tuned yet, for a catalogue entry the importer adds
// (datasets/src/authoring/suggest-defaults.ts, and so every course volume) and for a volume opened in the browser
// (apps/web/src/study/local/local-process.ts) alike: transparent over the background, a faint outer layer and an
// opaque inner one, colored by domain. Values are normalized to the data range (0-1), as transfer functions are
// (packages/quiz-schema/src/render-params.ts); the nodes have that file's shape, as this package imports no other.

export interface SuggestedTransferFunction {
  colorNodes: { value: number; color: string }[];
  opacityNodes: { value: number; opacity: number }[];
}

/** Where the background ends and the two layers lie, normalized to the data range. */
export interface TransferLevels {
  background: number;
  outer: number;
  inner: number;
}

export type SuggestionDomain = "medical" | "scientific";

const SCIENTIFIC = ["#3b4cc0", "#7da0f9", "#c9d7f0", "#f6c6ad", "#e7745b", "#b40426"];
// Dark to warm ivory, saturated enough to read on the white panel background.
const MEDICAL = ["#3a0c0c", "#6b2414", "#b5572c", "#e0b070", "#f7ecd8"];

/**
 * Where the background ends, from a histogram of equal bins over the data range (stats/histogram.ts): past the
 * dominant low-value peak, as a fraction of the range; 0.05 when the peak is not in the lower third (no background).
 */
export function backgroundCutoff(counts: readonly number[]): number {
  if (counts.length === 0) return 0.05;
  let mode = 0;
  for (let i = 1; i < counts.length; i++) if (counts[i]! > counts[mode]!) mode = i;
  if (mode > counts.length / 3) return 0.05;
  let i = mode;
  while (i < counts.length - 1 && counts[i]! > counts[mode]! * 0.02) i++;
  return Math.min(0.6, (i + 1) / counts.length);
}

/**
 * The two layers from the similarity map's representatives (normalized 0-1): a faint outer layer at the first
 * representative above the background, and an opaque inner one higher up (for CT, skin and bone). Without enough
 * representatives (none known yet, as when the browser opens a volume before its similarity map), fixed fractions
 * of the range above the background.
 */
export function transferLevels(counts: readonly number[], representatives: readonly number[] = []): TransferLevels {
  const background = backgroundCutoff(counts);
  const above = representatives.filter((r) => r > background + 0.02 && r < 0.97).sort((a, b) => a - b);
  const outer = above[0] ?? background + (1 - background) * 0.25;
  const upper = above.filter((r) => r > outer + 0.1);
  const inner = upper[Math.floor(upper.length / 2)] ?? Math.min(0.95, outer + (1 - outer) * 0.5);
  return { background, outer, inner };
}

/** The transfer function of those levels: medical data from dark red to ivory, other data cool to warm. */
export function suggestTransferFunction(levels: TransferLevels, domain: SuggestionDomain): SuggestedTransferFunction {
  const { background: lo, outer, inner } = levels;
  const r4 = (x: number) => Number(x.toFixed(4));
  const palette = domain === "medical" ? MEDICAL : SCIENTIFIC;
  const colorNodes =
    domain === "medical"
      ? [
          { value: 0, color: palette[0]! },
          { value: r4(lo), color: palette[1]! },
          { value: r4(outer), color: palette[2]! },
          { value: r4(inner), color: palette[3]! },
          { value: 1, color: palette[4]! },
        ]
      : palette.map((color, i) => ({ value: r4(lo + ((1 - lo) * i) / (palette.length - 1)), color }));
  if (colorNodes[0]!.value > 0) colorNodes.unshift({ value: 0, color: palette[0]! });
  const rampStart = Math.max(lo, inner - 0.08);
  const opacityNodes = [
    { value: 0, opacity: 0 },
    { value: r4(lo), opacity: 0 },
    { value: r4(outer), opacity: 0.015 },
    { value: r4(rampStart), opacity: 0.02 },
    { value: r4(inner), opacity: 0.3 },
    { value: 1, opacity: 0.5 },
  ].filter((n, i, all) => i === 0 || n.value > all[i - 1]!.value);
  return { colorNodes, opacityNodes };
}
