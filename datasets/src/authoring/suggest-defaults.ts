// Starting defaults for a volume that has none yet (a newly imported one): a transfer function that hides the
// background and ramps opacity over the rest of the histogram, an isovalue at the most representative isosurface
// (the similarity map's first pick), a three-quarter view and the shared default lighting. Meant to be edited.
import { DEFAULT_LIGHTING, type DatasetDefaults } from "@volumevisual/quiz-schema";
import { multiplyQuat, quatFromAxisAngle } from "@volumevisual/renderer/core";
import { computeSimilarityMap, histogram, type SimilarityRunner, type Volume } from "@volumevisual/volume";

const SCIENTIFIC = ["#3b4cc0", "#7da0f9", "#c9d7f0", "#f6c6ad", "#e7745b", "#b40426"];
// Dark to warm ivory, saturated enough to read on the white panel background.
const MEDICAL = ["#3a0c0c", "#6b2414", "#b5572c", "#e0b070", "#f7ecd8"];

/** Where the background ends: past the histogram's dominant low-value peak, as a fraction of the range. */
export function backgroundCutoff(volume: Volume): number {
  const h = histogram(volume, 256);
  const counts = h.counts;
  let mode = 0;
  for (let i = 1; i < counts.length; i++) if (counts[i]! > counts[mode]!) mode = i;
  if (mode > counts.length / 3) return 0.05;
  let i = mode;
  while (i < counts.length - 1 && counts[i]! > counts[mode]! * 0.02) i++;
  return Math.min(0.6, (i + 1) / counts.length);
}

/**
 * Two levels for a transfer function from the similarity map's representatives (normalized 0-1): a faint outer
 * layer at the first representative above the background, and an opaque inner one higher up (for CT, skin and
 * bone). Falls back to fixed fractions of the range when there are too few representatives.
 */
export function layers(representatives: number[], background: number): { outer: number; inner: number } {
  const above = representatives.filter((r) => r > background + 0.02 && r < 0.97).sort((a, b) => a - b);
  const outer = above[0] ?? background + (1 - background) * 0.25;
  const upper = above.filter((r) => r > outer + 0.1);
  const inner = upper[Math.floor(upper.length / 2)] ?? Math.min(0.95, outer + (1 - outer) * 0.5);
  return { outer, inner };
}

export async function suggestDefaults(
  volume: Volume,
  domain: "medical" | "scientific",
  runner?: SimilarityRunner,
): Promise<DatasetDefaults> {
  const lo = backgroundCutoff(volume);
  const map = await computeSimilarityMap(volume, { isovalues: 64, maxBlocks: 32, ...(runner ? { runner } : {}) });
  const [min, max] = volume.range;
  const norm = (v: number) => (max > min ? (v - min) / (max - min) : 0);
  const { outer, inner } = layers(map.representatives.map(norm), lo);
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
  const isovalue = min + inner * (max - min);
  // 20 degrees about x (top towards the viewer), then -30 about y: a three-quarter view from slightly above.
  // Turned 30 degrees about y after tilting 20 degrees about x: the three-quarter view the paper's figures use.
  const degree = Math.PI / 180;
  const turn = multiplyQuat(quatFromAxisAngle([0, 1, 0], -30 * degree), quatFromAxisAngle([1, 0, 0], 20 * degree));
  const rotation = turn.map((v) => Number(v.toFixed(6))) as [number, number, number, number];
  return {
    transferFunction: { colorNodes, opacityNodes },
    view: { rotation, translateX: 0, translateY: 0, scale: 1.4, projection: "perspective" },
    samplingRate: 1,
    lighting: { ...DEFAULT_LIGHTING },
    isovalue: Number(isovalue.toPrecision(6)),
    background: "#ffffff",
  };
}
