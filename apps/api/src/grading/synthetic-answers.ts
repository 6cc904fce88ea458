// Synthetic answers to parameter tasks, for the rubric validity suite (grading/validity.int.test.ts), the grader
// benchmark and the demo class (analytics/demo-class-plan.ts): the reference with one criterion broken, with the
// small slips of a careful student, and random settings of the task's enabled controls. Every answer changes only
// what the task lets a student change, except where a breaker must reach a criterion no enabled control affects (say
// so in its name).
import {
  mulberry32,
  RenderParamsSchema,
  type ParameterTask,
  type RenderParams,
  type RubricCriterion,
} from "@volumevisual/quiz-schema";
import {
  cameraDistanceInRadii,
  evaluateTransfer,
  multiplyQuat,
  normalizeQuat,
  quatFromAxisAngle,
} from "@volumevisual/renderer/core";
import { ciede2000, hexToLab } from "./ciede2000.ts";
import { parameterValue } from "./criteria.ts";

export interface Submission {
  name: string;
  params: RenderParams;
}

const clone = (p: RenderParams): RenderParams => structuredClone(p);
const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));
const hex = (rgb: readonly number[]) =>
  `#${rgb
    .map((c) =>
      Math.round(clamp(c, 0, 1) * 255)
        .toString(16)
        .padStart(2, "0"),
    )
    .join("")}`;

/** Turns the view by `degrees` about a screen axis (the camera's x or y), as a drag in the panel does. */
export function turned(p: RenderParams, axis: [number, number, number], degrees: number): RenderParams {
  const q = clone(p);
  const turn = quatFromAxisAngle(axis, (degrees * Math.PI) / 180);
  q.view.rotation = normalizeQuat(multiplyQuat(turn, q.view.rotation));
  return q;
}

/** Sets the transfer function's opacity over [from, to] to `opacity`, leaving it as it was outside. */
function withOpacityOver(p: RenderParams, from: number, to: number, opacity: number): RenderParams {
  const q = clone(p);
  const at = (v: number) => evaluateTransfer(p.transferFunction, v)[3];
  const eps = 0.004;
  const outside = q.transferFunction.opacityNodes.filter((n) => n.value < from - eps || n.value > to + eps);
  const edges = [
    ...(from - eps >= 0 ? [{ value: from - eps, opacity: at(from - eps) }] : []),
    { value: from, opacity },
    { value: to, opacity },
    ...(to + eps <= 1 ? [{ value: to + eps, opacity: at(to + eps) }] : []),
  ];
  q.transferFunction.opacityNodes = [...outside, ...edges].sort((a, b) => a.value - b.value);
  return q;
}

/** Sets the color at `value` to `color`, leaving the colors 0.02 away and beyond as they were. */
function withColorAt(p: RenderParams, value: number, color: string): RenderParams {
  const q = clone(p);
  const at = (v: number) => hex(evaluateTransfer(p.transferFunction, v).slice(0, 3));
  const eps = 0.02;
  const outside = q.transferFunction.colorNodes.filter((n) => Math.abs(n.value - value) > eps);
  const nodes = [
    ...(value - eps >= 0 ? [{ value: value - eps, color: at(value - eps) }] : []),
    { value, color },
    ...(value + eps <= 1 ? [{ value: value + eps, color: at(value + eps) }] : []),
  ];
  q.transferFunction.colorNodes = [...outside, ...nodes].sort((a, b) => a.value - b.value);
  return q;
}

const FAR_COLORS = ["#0000ff", "#00ff00", "#ff00ff", "#000000", "#ffffff", "#ff0000"];
/** Of a few strong colors, the one farthest (CIEDE2000) from `target`. */
function farFrom(target: string): string {
  const lab = hexToLab(target);
  return FAR_COLORS.reduce((best, c) => (ciede2000(hexToLab(c), lab) > ciede2000(hexToLab(best), lab) ? c : best));
}

function setParameter(p: RenderParams, name: string, value: number): RenderParams {
  const q = clone(p);
  const [group, field, part] = name.split(".") as [string, string | undefined, string | undefined];
  if (group === "samplingRate") q.samplingRate = clamp(value, 0.1, 16);
  else if (group === "isovalue") q.isovalue = value;
  else if (group === "lighting")
    (q.lighting as unknown as Record<string, number>)[field!] =
      field === "shininess" ? clamp(value, 1, 256) : clamp(value, 0, 1);
  else if (group === "view") (q.view as unknown as Record<string, number>)[field!] = clamp(value, -2, 2);
  else {
    const axis = field as "x" | "y" | "z";
    const [lo, hi] = q.cutting[axis];
    if (part === "min") q.cutting[axis] = [clamp(value, 0, hi), hi];
    else if (part === "max") q.cutting[axis] = [lo, clamp(value, lo, 1)];
    else {
      const mid = (lo + hi) / 2;
      const w = clamp(value, 0, 1);
      q.cutting[axis] = [clamp(mid - w / 2, 0, 1), clamp(mid + w / 2, 0, 1)];
    }
  }
  return q;
}

/** A color between `target` and `far`, about `deltaE` (CIEDE2000) from `target`: just past a color threshold. */
function colorAway(target: string, far: string, deltaE: number): string {
  const t = hexToRgb01(target);
  const f = hexToRgb01(far);
  const mix = (k: number) => hex(t.map((v, i) => v + k * (f[i]! - v)));
  let [lo, hi] = [0, 1];
  for (let i = 0; i < 30; i++) {
    const mid = (lo + hi) / 2;
    if (ciede2000(hexToLab(mix(mid)), hexToLab(target)) < deltaE) lo = mid;
    else hi = mid;
  }
  return mix(hi);
}
const hexToRgb01 = (h: string) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);

/** Keeps `fraction` of the volume by widening the kept part along its narrowest axis. */
function keeping(p: RenderParams, fraction: number): RenderParams {
  const q = clone(p);
  const axes = (["x", "y", "z"] as const).map((a) => ({ a, w: q.cutting[a][1] - q.cutting[a][0] }));
  const narrow = axes.sort((u, v) => u.w - v.w)[0]!;
  const rest = axes.filter((x) => x.a !== narrow.a).reduce((f, x) => f * x.w, 1);
  const [lo, hi] = q.cutting[narrow.a];
  const mid = (lo + hi) / 2;
  const w = clamp(fraction / rest, 0, 1);
  const start = clamp(mid - w / 2, 0, 1 - w);
  q.cutting[narrow.a] = [start, start + w];
  return q;
}

/**
 * The reference with `c` broken just past its line, as the slip a student makes about that aspect alone (an
 * opacity a little too high, a color past zero credit, a view a little too far). `unlocked` is set where the
 * break needs a control the task keeps locked.
 */
export function breakCriterion(task: ParameterTask, c: RubricCriterion): Submission & { unlocked?: true } {
  const p = task.reference;
  switch (c.kind) {
    case "parameter-range": {
      const v = parameterValue(p, c.parameter);
      const span = c.min !== undefined && c.max !== undefined ? c.max - c.min : Math.abs(v) || 1;
      const target = c.min !== undefined ? c.min - Math.max(0.1 * span, 0.05 * Math.abs(c.min)) : c.max! + 0.1 * span;
      return { name: `${c.parameter} just out of range`, params: setParameter(p, c.parameter, target) };
    }
    case "cutting-box": {
      if (c.mode === "enclose" && c.maxKeptFraction !== undefined)
        return { name: "cutting planes keep too much", params: keeping(p, c.maxKeptFraction * 1.25) };
      const q = clone(p);
      q.cutting.x = [clamp(c.box.x[0] + 0.3 * (c.box.x[1] - c.box.x[0]), 0, 1), q.cutting.x[1]];
      return { name: "cutting into the region", params: q };
    }
    case "tf-color": {
      const zero = c.zeroCreditDeltaE ?? c.fullCreditDeltaE;
      const color = colorAway(c.target, farFrom(c.target), zero + 3);
      return { name: `color at ${c.value} just past zero credit`, params: withColorAt(p, c.value, color) };
    }
    case "tf-opacity": {
      if (c.min !== undefined)
        return { name: `too faint over ${c.from}-${c.to}`, params: withOpacityOver(p, c.from, c.to, c.min * 0.6) };
      return {
        name: `a little opaque over ${c.from}-${c.to}`,
        params: withOpacityOver(p, c.from, c.to, Math.min(1, c.max! + 0.05)),
      };
    }
    case "image-ssim":
      // No other criterion of these tasks measures the view, so a turned view breaks the image alone; where the
      // task locks viewing no student can do this, but it still tests the criterion.
      return {
        name: "view turned 90 degrees",
        params: turned(p, [0, 1, 0], 90),
        ...(!task.scene.controls.viewing && { unlocked: true as const }),
      };
    case "view-range": {
      const q = clone(p);
      if (c.measure === "scale") q.view.scale = c.max !== undefined ? c.max * 1.15 : c.min! * 0.85;
      else {
        // The camera's distance falls as the scale grows: find the scale that puts it just past the bound.
        const goal = c.min !== undefined ? c.min * 0.92 : c.max! * 1.08;
        let [lo, hi] = [0.05, 20];
        for (let i = 0; i < 40; i++) {
          const mid = Math.sqrt(lo * hi);
          if (cameraDistanceInRadii({ ...p.view, scale: mid }) > goal) lo = mid;
          else hi = mid;
        }
        q.view.scale = Math.sqrt(lo * hi);
      }
      return { name: `${c.measure} just out of range`, params: q };
    }
    case "view-direction":
      return {
        name: `${c.volumeAxis} ${c.maxAngleDeg + 15} degrees from ${c.screen}`,
        params: turned(p, [0, 0, 1], c.maxAngleDeg + 15),
      };
    case "lighting-on": {
      const q = clone(p);
      if (c.minDiffuse !== undefined) q.lighting.diffuse = c.minDiffuse * 0.7;
      else q.lighting.enabled = false;
      return { name: c.minDiffuse !== undefined ? "diffuse light too weak" : "lighting off", params: q };
    }
    case "manual":
      return { name: "manual", params: clone(p) };
  }
}

/** The small slips of a careful student: a few degrees, a few percent, a hundredth wider, per enabled control. */
export function perturbations(task: ParameterTask): Submission[] {
  const p = task.reference;
  const c = task.scene.controls;
  const out: Submission[] = [];
  if (c.viewing) {
    out.push({ name: "rotated 3 degrees about x", params: turned(p, [1, 0, 0], 3) });
    out.push({ name: "rotated 3 degrees about y", params: turned(p, [0, 1, 0], -3) });
    const q = clone(p);
    q.view.scale *= 1.04;
    out.push({ name: "scale 4% larger", params: q });
  }
  if (c.transferFunction) {
    for (const f of [0.95, 1.05]) {
      const q = clone(p);
      q.transferFunction.opacityNodes = q.transferFunction.opacityNodes.map((n) => ({
        ...n,
        opacity: clamp(n.opacity * f, 0, 1),
      }));
      out.push({ name: `opacities ${f < 1 ? "5% lower" : "5% higher"}`, params: q });
    }
    const q = clone(p);
    q.transferFunction.colorNodes = q.transferFunction.colorNodes.map((n) => {
      const rgb = evaluateTransfer(p.transferFunction, n.value)
        .slice(0, 3)
        .map((v, i) => v + (i === 0 ? 0.03 : -0.03));
      return { ...n, color: hex(rgb) };
    });
    out.push({ name: "colors a shade off", params: q });
  }
  if (c.cutting) {
    const q = clone(p);
    let changed = false;
    for (const axis of ["x", "y", "z"] as const) {
      const [lo, hi] = q.cutting[axis];
      if (lo > 0 || hi < 1) {
        q.cutting[axis] = [clamp(lo - 0.01, 0, 1), clamp(hi + 0.01, 0, 1)];
        changed = true;
      }
    }
    if (changed) out.push({ name: "cutting planes 0.01 wider", params: q });
  }
  if (c.lighting && p.lighting.enabled) {
    for (const d of [-0.03, 0.03]) {
      const q = clone(p);
      q.lighting.ambient = clamp(q.lighting.ambient + d, 0, 1);
      q.lighting.diffuse = clamp(q.lighting.diffuse - d, 0, 1);
      q.lighting.specular = clamp(q.lighting.specular + d, 0, 1);
      out.push({ name: `lighting ${d > 0 ? "+" : "-"}0.03`, params: q });
    }
  }
  if (c.samplingRate) {
    const q = clone(p);
    q.samplingRate = p.samplingRate * 0.85;
    out.push({ name: "sampling rate 15% lower", params: q });
  }
  return out;
}

/** A seeded generator, so the random answers are the same on every run. */
export const seeded = mulberry32;

/** Random settings of the task's enabled controls, starting from its initial state. */
export function randomAnswer(task: ParameterTask, random: () => number, name = "random"): Submission {
  const q = clone(task.scene.initial);
  const c = task.scene.controls;
  const between = (lo: number, hi: number) => lo + (hi - lo) * random();
  const logBetween = (lo: number, hi: number) => Math.exp(between(Math.log(lo), Math.log(hi)));
  if (c.transferFunction) {
    const stops = 2 + Math.floor(random() * 4);
    q.transferFunction.opacityNodes = [
      { value: 0, opacity: between(0, 0.3) },
      ...Array.from({ length: stops }, () => ({ value: between(0.02, 0.98), opacity: random() })),
      { value: 1, opacity: between(0, 1) },
    ].sort((a, b) => a.value - b.value);
    q.transferFunction.colorNodes = [0, ...Array.from({ length: stops }, () => between(0.02, 0.98)), 1]
      .sort((a, b) => a - b)
      .map((value) => ({ value, color: hex([random(), random(), random()]) }));
  }
  if (c.cutting)
    for (const axis of ["x", "y", "z"] as const) {
      const a = random() < 0.5 ? 0 : between(0, 0.6);
      const b = random() < 0.5 ? 1 : between(a + 0.1, 1);
      q.cutting[axis] = [a, Math.min(1, b)];
    }
  if (c.lighting)
    q.lighting = {
      enabled: random() < 0.6,
      ambient: random(),
      diffuse: random(),
      specular: random(),
      shininess: logBetween(1, 256),
      contrast: random(),
    };
  if (c.viewing) {
    const axis = normalizeQuat([between(-1, 1), between(-1, 1), between(-1, 1), 0]);
    q.view.rotation = normalizeQuat(
      multiplyQuat(quatFromAxisAngle([axis[0], axis[1], axis[2]], between(0, 2 * Math.PI)), q.view.rotation),
    );
    q.view.scale = logBetween(0.3, 3);
  }
  if (c.samplingRate) q.samplingRate = logBetween(0.25, 4);
  return { name, params: RenderParamsSchema.parse(q) };
}
