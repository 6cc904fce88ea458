// The rubric editor's catalogue of criterion kinds (packages/quiz-schema quiz/rubric.ts): what each is called, the
// one sentence that explains it (from rubric.ts's doc comments), what a new one starts with, and the arithmetic of
// the editor's list (a free id, the points' sum, "make points match").
import type { RenderParams, RubricCriterion } from "@volumevisual/quiz-schema";
import type { DraftQuestion } from "../question-props.ts";
import { boxFromCutting, roundTo, suggestedMaxKept, tfColorAt } from "./pickers.ts";

export type DraftCriterion = DraftQuestion<"parameter-task">["rubric"]["criteria"][number];
export type CriterionKind = RubricCriterion["kind"];
export type DraftCriterionOf<K extends CriterionKind> = Extract<DraftCriterion, { kind: K }>;

export const CRITERION_KINDS: readonly { kind: CriterionKind; name: string; explanation: string; stem: string }[] = [
  {
    kind: "parameter-range",
    name: "Parameter range",
    explanation: "Full points when the chosen parameter lies in [min, max]; either bound may be left open.",
    stem: "range",
  },
  {
    kind: "cutting-box",
    name: "Cutting box",
    explanation:
      "Cutting planes against a feature's box: enclose keeps the box (and at most a fraction of the volume), exclude cuts it away.",
    stem: "cutting",
  },
  {
    kind: "tf-color",
    name: "Transfer function color",
    explanation:
      "The transfer function's color at a value against a target color (CIEDE2000): full points up to one ΔE, falling linearly to none at another.",
    stem: "color",
  },
  {
    kind: "tf-opacity",
    name: "Transfer function opacity",
    explanation:
      "The transfer function's highest, lowest or average opacity over a range of values must lie in [min, max].",
    stem: "opacity",
  },
  {
    kind: "image-ssim",
    name: "Image similarity",
    explanation:
      "SSIM between the student's rendering and the reference's, both rendered the same way: full points from one similarity, none at another.",
    stem: "image",
  },
  {
    kind: "view-range",
    name: "View size",
    explanation:
      "How large the volume appears: the view's scale (1 fits the volume) or the camera's distance in radii of the volume.",
    stem: "view",
  },
  {
    kind: "view-direction",
    name: "View direction",
    explanation: "After the view's rotation, a volume axis points in a screen direction, within an angle.",
    stem: "direction",
  },
  {
    kind: "lighting-on",
    name: "Lighting on",
    explanation: "Lighting (Blinn-Phong shading) is on, optionally with at least some diffuse light so gradients show.",
    stem: "lighting",
  },
  {
    kind: "manual",
    name: "Judged by a person",
    explanation:
      "A person judges it (for example natural colors); the guidance tells the grader what earns the points.",
    stem: "judged",
  },
];

export const kindInfo = (kind: CriterionKind) => CRITERION_KINDS.find((k) => k.kind === kind)!;

/** The first of `<stem>`, `<stem>2`, ... that no criterion uses. */
export function freeCriterionId(taken: Iterable<string>, stem: string): string {
  const used = new Set(taken);
  if (!used.has(stem)) return stem;
  for (let n = 2; ; n++) if (!used.has(`${stem}${n}`)) return `${stem}${n}`;
}

/**
 * A new criterion of `kind`: valid as it stands, with a label that gives no threshold away, and, where a setting
 * helps, taken from the reference (so the reference earns it from the start).
 */
export function newCriterion(
  kind: CriterionKind,
  id: string,
  points: number,
  reference: RenderParams | null,
): DraftCriterion {
  const base = { id, points };
  switch (kind) {
    case "parameter-range": {
      const lighting = reference?.lighting.diffuse ?? 0.7;
      const range = { min: roundTo(Math.max(0, lighting - 0.1)), max: roundTo(Math.min(1, lighting + 0.1)) };
      return { ...base, kind, label: "The diffuse light is set as asked", parameter: "lighting.diffuse", ...range };
    }
    case "cutting-box": {
      const cut = reference?.cutting;
      return {
        ...base,
        kind,
        label: "The cutting planes keep the feature",
        mode: "enclose",
        box: cut ? boxFromCutting(cut) : { x: [0.25, 0.75], y: [0.25, 0.75], z: [0.25, 0.75] },
        ...(cut && suggestedMaxKept(cut) < 1 && { maxKeptFraction: suggestedMaxKept(cut) }),
      };
    }
    case "tf-color":
      return {
        ...base,
        kind,
        label: "The feature has the asked color",
        value: 0.5,
        target: reference ? tfColorAt(reference.transferFunction, 0.5) : "#ff8c1a",
        fullCreditDeltaE: 10,
        zeroCreditDeltaE: 30,
      };
    case "tf-opacity":
      return {
        ...base,
        kind,
        label: "The feature is shown",
        from: 0.4,
        to: 0.6,
        statistic: "max",
        min: 0.1,
      };
    case "image-ssim":
      return {
        ...base,
        kind,
        label: "Your rendering looks like the reference",
        mode: "dvr",
        fullCreditAt: 0.9,
        zeroCreditAt: 0.5,
      };
    case "view-range":
      return {
        ...base,
        kind,
        label: "The volume is neither too far nor too close",
        measure: "scale",
        min: 0.8,
        max: 1.5,
      };
    case "view-direction":
      return { ...base, kind, label: "The volume is upright", volumeAxis: "+y", screen: "up", maxAngleDeg: 30 };
    case "lighting-on":
      return { ...base, kind, label: "Lighting is on" };
    case "manual":
      return { ...base, kind, label: "A person judges the result", guidance: "Describe what earns the points." };
  }
}

const hundredths = (x: number) => Math.round(x * 100);

/** The criteria's points added up, to hundredths (the editor's sum line and the check against the question). */
export const sumPoints = (criteria: readonly { points: number }[]): number =>
  criteria.reduce((n, c) => n + hundredths(c.points), 0) / 100;

/**
 * The criteria's points scaled to add up to exactly `total`, each to hundredths and kept above 0 (largest
 * remainders get the leftover hundredths), so "make points match" never leaves a sum of 99.99.
 */
export function scalePoints(points: readonly number[], total: number): number[] {
  const sum = points.reduce((n, p) => n + p, 0);
  const target = hundredths(total);
  // Each criterion needs at least a hundredth of a point.
  if (points.length === 0 || sum <= 0 || target < points.length) return [...points];
  const exact = points.map((p) => (p / sum) * target);
  const floors = exact.map((x) => Math.max(1, Math.floor(x)));
  let left = target - floors.reduce((n, f) => n + f, 0);
  const order = exact.map((x, i) => ({ i, r: x - Math.floor(x) })).sort((a, b) => b.r - a.r || a.i - b.i);
  for (let k = 0; left > 0; k = (k + 1) % order.length, left--) floors[order[k]!.i]! += 1;
  for (let k = order.length - 1; left < 0; k = (k - 1 + order.length) % order.length) {
    const i = order[k]!.i;
    if (floors[i]! > 1) {
      floors[i]! -= 1;
      left++;
    }
  }
  return floors.map((f) => f / 100);
}
