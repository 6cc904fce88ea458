// Rubric criteria, scored from a submitted RenderParams with the renderer's own conventions
// (@volumevisual/renderer/core: transfer function evaluation, camera distance, quaternion rotation), so a criterion
// means what the student saw, and, for image similarity, from the measured similarity of the student's render to
// the reference (grade-answer.ts renders both). Each result carries a sentence a student understands: what was
// measured and what full points need. `manual` criteria stay pending for a person.
import type {
  RenderParams,
  Rubric,
  RubricCriterion,
  RubricParameter,
  ScreenDirection,
} from "@volumevisual/quiz-schema";
import { parameterValue } from "@volumevisual/quiz-schema";
import {
  axisAngleDeg,
  cameraDistanceInRadii,
  evaluateTransfer,
  opacityStatistic as opacityOfTransfer,
} from "@volumevisual/renderer/core";
import { ciede2000, hexToLab, srgbToLab } from "./ciede2000.ts";
import { colorName } from "./color-names.ts";

export interface CriterionCheck {
  id: string;
  label: string;
  maxPoints: number;
  /** null: not decided yet (a `manual` criterion, or an image criterion without a measured similarity). */
  points: number | null;
  /** What was measured and what full points need, for the student after release and for staff. */
  comment: string;
}

/** What image criteria need from the renders: the similarity of the student's render to the reference, per mode. */
export type ImageSimilarity = (mode: "dvr" | "ir") => number | undefined;

/** Re-exported for the grader's other modules: the definition is shared with the rubric editor (quiz-schema). */
export { parameterValue };

/** The name of a parameter in the words of the control panel. */
export function parameterName(name: RubricParameter): string {
  const [group, field, part] = name.split(".") as [string, string | undefined, string | undefined];
  if (group === "samplingRate") return "The sampling rate";
  if (group === "isovalue") return "The isovalue";
  if (group === "lighting") return `The ${field === "contrast" ? "lighting contrast" : `${field} light`}`;
  if (group === "view") return `The view's ${field === "translateX" ? "horizontal" : "vertical"} shift`;
  const axis = (field ?? "").toUpperCase();
  if (part === "width") return `The part kept along ${axis}`;
  return `The ${part === "min" ? "lower" : "upper"} ${axis} cutting plane`;
}

const SCREEN_WORDS: Record<ScreenDirection, string> = {
  right: "right",
  left: "left",
  up: "up",
  down: "down",
  "toward-viewer": "toward you",
  "away-from-viewer": "away from you",
};

const round = (x: number, digits = 3) => Math.round(x * 10 ** digits) / 10 ** digits;
const fixed = (x: number, digits = 2) => x.toFixed(digits);
const inRange = (v: number, min?: number, max?: number) =>
  (min === undefined || v >= min) && (max === undefined || v <= max);
const wanted = (min?: number, max?: number, f: (x: number) => string = String) =>
  min !== undefined && max !== undefined
    ? `${f(min)} to ${f(max)}`
    : min !== undefined
      ? `at least ${f(min)}`
      : `at most ${f(max!)}`;
const boxWords = (b: { x: [number, number]; y: [number, number]; z: [number, number] }) =>
  `x ${b.x[0]}-${b.x[1]}, y ${b.y[0]}-${b.y[1]}, z ${b.z[0]}-${b.z[1]}`;

/** Linear falloff: full points up to `full`, none from `zero` on. */
function falloff(value: number, full: number, zero: number, points: number, higherIsBetter: boolean): number {
  const [good, bad] = higherIsBetter ? [value >= full, value <= zero] : [value <= full, value >= zero];
  if (good) return points;
  if (bad || full === zero) return 0;
  return round((points * (value - zero)) / (full - zero));
}

/** The transfer function's color (sRGB, 0-1) at a normalized value: what a `tf-color` criterion judges. */
export function tfColorAt(p: RenderParams, value: number): [number, number, number] {
  const [r, g, b] = evaluateTransfer(p.transferFunction, value);
  return [r, g, b];
}

/** The statistic over the params' transfer function (renderer core `opacityStatistic`, shared with the editor). */
export const opacityStatistic = (p: RenderParams, from: number, to: number, statistic: "max" | "min" | "mean") =>
  opacityOfTransfer(p.transferFunction, from, to, statistic);

const STATISTIC_WORDS = { max: "highest", min: "lowest", mean: "average" } as const;

export function checkCriterion(c: RubricCriterion, p: RenderParams, similarity?: ImageSimilarity): CriterionCheck {
  const base = { id: c.id, label: c.label, maxPoints: c.points };
  const all = (ok: boolean, comment: string): CriterionCheck => ({ ...base, points: ok ? c.points : 0, comment });
  switch (c.kind) {
    case "parameter-range": {
      const v = parameterValue(p, c.parameter);
      return all(
        inRange(v, c.min, c.max),
        `${parameterName(c.parameter)} is ${round(v)}; full points need ${wanted(c.min, c.max)}.`,
      );
    }
    case "cutting-box": {
      const axes = ["x", "y", "z"] as const;
      const kept = axes.map((a) => p.cutting[a]);
      const fraction = kept.reduce((f, [lo, hi]) => f * (hi - lo), 1);
      const percent = `${round(fraction * 100, 1)}%`;
      if (c.mode === "enclose") {
        const encloses = axes.every((a, i) => kept[i]![0] <= c.box[a][0] && kept[i]![1] >= c.box[a][1]);
        const tight = c.maxKeptFraction === undefined || fraction <= c.maxKeptFraction + 1e-9;
        const need = `full points need the kept part to contain the region ${boxWords(c.box)}${
          c.maxKeptFraction === undefined
            ? ""
            : ` and to keep at most ${round(c.maxKeptFraction * 100, 1)}% of the volume`
        }`;
        const found = !encloses
          ? "The cutting planes cut into the region that must stay"
          : !tight
            ? `The cutting planes keep ${percent} of the volume, more than needed`
            : `The cutting planes keep ${percent} of the volume, around the region that must stay`;
        return all(encloses && tight, `${found}; ${need}.`);
      }
      const apart = axes.some((a, i) => kept[i]![1] <= c.box[a][0] || kept[i]![0] >= c.box[a][1]);
      return all(
        apart,
        `${apart ? "The region is cut away" : "Part of the region is still kept"}; full points need the cutting planes to remove the region ${boxWords(c.box)}.`,
      );
    }
    case "tf-color": {
      const dE = ciede2000(srgbToLab(tfColorAt(p, c.value)), hexToLab(c.target));
      const zero = c.zeroCreditDeltaE ?? c.fullCreditDeltaE;
      const none = zero > c.fullCreditDeltaE ? `, and none are given from ΔE ${zero}` : "";
      return {
        ...base,
        points: falloff(dE, c.fullCreditDeltaE, zero, c.points, false),
        comment: `The color at value ${fixed(c.value)} is ΔE ${round(dE, 1)} from the target ${colorName(c.target)} (${c.target}); full points need ΔE ${c.fullCreditDeltaE} or less${none}.`,
      };
    }
    case "tf-opacity": {
      const v = opacityStatistic(p, c.from, c.to, c.statistic);
      return all(
        inRange(v, c.min, c.max),
        `The ${STATISTIC_WORDS[c.statistic]} opacity over values ${fixed(c.from)}-${fixed(c.to)} is ${fixed(v, 3)}; full points need ${wanted(c.min, c.max)}.`,
      );
    }
    case "view-range": {
      if (c.measure === "scale")
        return all(
          inRange(p.view.scale, c.min, c.max),
          `The view's scale is ${fixed(p.view.scale)}; full points need ${wanted(c.min, c.max)}.`,
        );
      const d = cameraDistanceInRadii(p.view);
      return all(
        inRange(d, c.min, c.max),
        `The camera is ${fixed(d)} radii of the volume from its center; full points need ${wanted(c.min, c.max)}.`,
      );
    }
    case "view-direction": {
      const angle = axisAngleDeg(p.view.rotation, c.volumeAxis, c.screen);
      return all(
        angle <= c.maxAngleDeg,
        `The volume's ${c.volumeAxis} axis is ${Math.round(angle)}° away from pointing ${SCREEN_WORDS[c.screen]} on the screen; full points need ${c.maxAngleDeg}° or less.`,
      );
    }
    case "lighting-on": {
      const ok = p.lighting.enabled && (c.minDiffuse === undefined || p.lighting.diffuse >= c.minDiffuse);
      const need =
        c.minDiffuse === undefined ? "lighting on" : `lighting on with diffuse light ${c.minDiffuse} or more`;
      return all(
        ok,
        `${p.lighting.enabled ? `Lighting is on, with diffuse light ${round(p.lighting.diffuse)}` : "Lighting is off"}; full points need ${need}.`,
      );
    }
    case "image-ssim": {
      const s = similarity?.(c.mode);
      if (s === undefined) return { ...base, points: null, comment: "Needs the rendered images." };
      return {
        ...base,
        points: falloff(s, c.fullCreditAt, c.zeroCreditAt, c.points, true),
        comment: `Your ${c.mode === "dvr" ? "direct volume rendering" : "isosurface rendering"} has a similarity of ${fixed(s)} to the reference (1 is identical; only what either image shows is compared); full points need ${fixed(c.fullCreditAt)} or more, and none are given below ${fixed(c.zeroCreditAt)}.`,
      };
    }
    case "manual":
      return { ...base, points: null, comment: "A person will judge this." };
  }
}

export function checkRubric(rubric: Rubric, p: RenderParams, similarity?: ImageSimilarity): CriterionCheck[] {
  return rubric.criteria.map((c) => checkCriterion(c, p, similarity));
}
