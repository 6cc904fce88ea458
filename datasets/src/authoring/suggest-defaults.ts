// Starting defaults for a volume that has none yet (a newly imported one): the shared suggested transfer function
// (packages/volume/src/stats/suggest-transfer-function.ts, which the browser's own volumes use too) with its layers
// placed at the similarity map's representatives, an isovalue at the opaque inner layer, a three-quarter view and
// the shared default lighting. Meant to be edited.
import { DEFAULT_LIGHTING, type DatasetDefaults } from "@volumevisual/quiz-schema";
import { multiplyQuat, quatFromAxisAngle } from "@volumevisual/renderer/core";
import {
  computeSimilarityMap,
  histogram,
  suggestTransferFunction,
  transferLevels,
  type SimilarityRunner,
  type Volume,
} from "@volumevisual/volume";

export async function suggestDefaults(
  volume: Volume,
  domain: "medical" | "scientific",
  runner?: SimilarityRunner,
): Promise<DatasetDefaults> {
  const map = await computeSimilarityMap(volume, { isovalues: 64, maxBlocks: 32, ...(runner ? { runner } : {}) });
  const [min, max] = volume.range;
  const norm = (v: number) => (max > min ? (v - min) / (max - min) : 0);
  const levels = transferLevels(histogram(volume, 256).counts, map.representatives.map(norm));
  const isovalue = min + levels.inner * (max - min);
  // Turned 30 degrees about y after tilting 20 degrees about x: the three-quarter view the paper's figures use.
  const degree = Math.PI / 180;
  const turn = multiplyQuat(quatFromAxisAngle([0, 1, 0], -30 * degree), quatFromAxisAngle([1, 0, 0], 20 * degree));
  const rotation = turn.map((v) => Number(v.toFixed(6))) as [number, number, number, number];
  return {
    transferFunction: suggestTransferFunction(levels, domain),
    view: { rotation, translateX: 0, translateY: 0, scale: 1.4, projection: "perspective" },
    samplingRate: 1,
    lighting: { ...DEFAULT_LIGHTING },
    isovalue: Number(isovalue.toPrecision(6)),
    background: "#ffffff",
  };
}
