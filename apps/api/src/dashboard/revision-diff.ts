// What one saved version of an answer changed from the one before, and whether the submitted answer "appeared all
// at once". Pure, so that the rules are tested on their own (revision-diff.test.ts) and read the same in
// docs/grading.md "Answer revisions".
import type { AllAtOnce, AnswerValue, RenderParams, RevisionChange } from "@volumevisual/quiz-schema";

/**
 * The player saves an answer at most 2 s into continuous editing (apps/web/src/quiz/save/answer-saver.ts), so a
 * save made by hand carries the one or two settings touched in that time. A final save that changes this many
 * settings at once was typed in or pasted from elsewhere.
 */
export const MANY_SETTINGS = 4;
/** Characters a text answer's final save adds at once before it counts as pasted: a long paragraph, not a word or
 * a sentence typed within one debounce. */
export const LARGE_PASTE = 200;

const EPS = 1e-9;
const same = (a: number, b: number) => Math.abs(a - b) <= EPS * Math.max(1, Math.abs(a));
const num = (n: number) => String(Math.round(n * 1000) / 1000);

interface Setting {
  key: string;
  label: string;
  /** The change in words, or null when the two are the same. */
  diff(a: RenderParams, b: RenderParams): string | null;
}

const scalar = (key: string, label: string, get: (p: RenderParams) => number): Setting => ({
  key,
  label,
  diff: (a, b) => (same(get(a), get(b)) ? null : `${num(get(a))} → ${num(get(b))}`),
});
const flag = (key: string, label: string, get: (p: RenderParams) => boolean): Setting => ({
  key,
  label,
  diff: (a, b) => (get(a) === get(b) ? null : `${get(a) ? "on" : "off"} → ${get(b) ? "on" : "off"}`),
});
const text = (key: string, label: string, get: (p: RenderParams) => string): Setting => ({
  key,
  label,
  diff: (a, b) => (get(a) === get(b) ? null : `${get(a)} → ${get(b)}`),
});
const span = (axis: "x" | "y" | "z"): Setting => ({
  key: `cutting.${axis}`,
  label: `Cutting ${axis}`,
  diff: (a, b) => {
    const [p, q] = [a.cutting[axis], b.cutting[axis]];
    return same(p[0], q[0]) && same(p[1], q[1]) ? null : `[${num(p[0])}, ${num(p[1])}] → [${num(q[0])}, ${num(q[1])}]`;
  },
});
function nodes<T extends { value: number }>(
  key: string,
  label: string,
  get: (p: RenderParams) => T[],
  equal: (x: T, y: T) => boolean,
): Setting {
  return {
    key,
    label,
    diff: (a, b) => {
      const [p, q] = [get(a), get(b)];
      if (p.length === q.length && p.every((n, i) => equal(n, q[i]!))) return null;
      return p.length === q.length ? `${q.length} nodes, moved or changed` : `${p.length} → ${q.length} nodes`;
    },
  };
}

/** Every setting of RenderParams a student can change, one entry each, in the order of the control panel. */
export const SETTINGS: readonly Setting[] = [
  text("dataset", "Data set", (p) => (p.dataset.variable ? `${p.dataset.id} (${p.dataset.variable})` : p.dataset.id)),
  nodes(
    "transferFunction.opacity",
    "Opacity transfer function",
    (p) => p.transferFunction.opacityNodes,
    (x, y) => same(x.value, y.value) && same(x.opacity, y.opacity),
  ),
  nodes(
    "transferFunction.color",
    "Color transfer function",
    (p) => p.transferFunction.colorNodes,
    (x, y) => same(x.value, y.value) && x.color.toLowerCase() === y.color.toLowerCase(),
  ),
  scalar("samplingRate", "Sampling rate", (p) => p.samplingRate),
  flag("lighting.enabled", "Lighting", (p) => p.lighting.enabled),
  scalar("lighting.ambient", "Ambient light", (p) => p.lighting.ambient),
  scalar("lighting.diffuse", "Diffuse light", (p) => p.lighting.diffuse),
  scalar("lighting.specular", "Specular light", (p) => p.lighting.specular),
  scalar("lighting.shininess", "Shininess", (p) => p.lighting.shininess),
  scalar("lighting.contrast", "Contrast", (p) => p.lighting.contrast),
  span("x"),
  span("y"),
  span("z"),
  {
    key: "view.rotation",
    label: "Rotation",
    diff: (a, b) => {
      // q and -q are the same rotation; the angle between them is 2 acos |q·p|.
      const dot = Math.abs(a.view.rotation.reduce((n, x, i) => n + x * b.view.rotation[i]!, 0));
      const degrees = (2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI;
      return degrees < 0.05 ? null : `turned ${degrees.toFixed(1)}°`;
    },
  },
  scalar("view.translateX", "Translate x", (p) => p.view.translateX),
  scalar("view.translateY", "Translate y", (p) => p.view.translateY),
  scalar("view.scale", "Scale", (p) => p.view.scale),
  text("view.projection", "Projection", (p) => p.view.projection),
  scalar("isovalue", "Isovalue", (p) => p.isovalue),
  flag("axes", "Axes", (p) => p.axes),
  text("background", "Background", (p) => p.background.toLowerCase()),
];

/** The settings that differ between two RenderParams, in the order of `SETTINGS`. */
export function renderParamsChanges(before: RenderParams, after: RenderParams): RevisionChange[] {
  const out: RevisionChange[] = [];
  for (const s of SETTINGS) {
    const detail = s.diff(before, after);
    if (detail !== null) out.push({ setting: s.key, label: s.label, detail });
  }
  return out;
}

const choiceWords = (v: AnswerValue): string =>
  v.kind === "single-choice"
    ? (v.optionId ?? "nothing")
    : v.kind === "multiple-choice"
      ? v.optionIds.length === 0
        ? "nothing"
        : [...v.optionIds].sort().join(", ")
      : "";

/**
 * What `after` changed from `before` (null: the first revision, compared with `initial`, the question's starting
 * parameters for a parameter task).
 */
export function answerChanges(
  before: AnswerValue | null,
  after: AnswerValue,
  initial: RenderParams | null,
): RevisionChange[] {
  if (after.kind === "parameter-task") {
    const from = before?.kind === "parameter-task" ? before.params : initial;
    return from ? renderParamsChanges(from, after.params) : [];
  }
  if (after.kind === "text") {
    const old = before?.kind === "text" ? before.text : "";
    if (old === after.text) return [];
    const delta = after.text.length - old.length;
    const sign = delta > 0 ? `+${delta}` : String(delta);
    return [{ setting: "text", label: "Text", detail: `${sign} characters (${after.text.length} in all)` }];
  }
  const was = before ? choiceWords(before) : "nothing";
  const now = choiceWords(after);
  return was === now ? [] : [{ setting: "choice", label: "Choice", detail: `${was} → ${now}` }];
}

/**
 * Whether the latest revision (the submitted answer) looks as if it appeared all at once, by the first rule that
 * holds, for text and parameter answers (a choice is one click, whatever the student did):
 * 1. single-save: the answer was saved once, with something in it (text, or parameters changed from the start);
 * 2. many-settings-at-once: a parameter answer's last save changed `MANY_SETTINGS` or more settings;
 * 3. large-paste: a text answer's last save added `LARGE_PASTE` or more characters.
 */
export function allAtOnce(
  revisions: readonly { value: AnswerValue; changes: readonly RevisionChange[] }[],
): AllAtOnce | null {
  const last = revisions.at(-1);
  if (!last) return null;
  const kind = last.value.kind;
  if (kind === "single-choice" || kind === "multiple-choice") return null;
  if (revisions.length === 1) {
    if (last.changes.length === 0) return null;
    return {
      rule: "single-save",
      message:
        kind === "text"
          ? `The answer was saved once, complete (${last.value.kind === "text" ? last.value.text.length : 0} characters): no drafts before it.`
          : `The answer was saved once, with ${last.changes.length} setting(s) changed from the start: no steps before it.`,
    };
  }
  if (kind === "parameter-task" && last.changes.length >= MANY_SETTINGS)
    return {
      rule: "many-settings-at-once",
      message: `The submitted answer's last save changed ${last.changes.length} settings at once (${last.changes
        .map((c) => c.label.toLowerCase())
        .join(", ")}); a save made by hand changes one or two.`,
    };
  if (kind === "text" && last.value.kind === "text") {
    const before = revisions.at(-2)!.value;
    const added = last.value.text.length - (before.kind === "text" ? before.text.length : 0);
    if (added >= LARGE_PASTE)
      return {
        rule: "large-paste",
        message: `The submitted answer's last save added ${added} characters at once (pasted?); typing adds far fewer between two saves.`,
      };
  }
  return null;
}
