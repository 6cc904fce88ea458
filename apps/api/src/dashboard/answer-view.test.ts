// The values each rubric kind checks in an answer, against hand-worked settings, every kind of
// packages/quiz-schema/src/quiz/rubric.ts once at least; and the mode a task is worked in for Q12 and Q18 of the
// paper quiz, whose reference images are isosurfaces of tasks worked in DVR.
import { readFileSync } from "node:fs";
import {
  defaultRenderParams,
  RubricCriterionSchema,
  taskMode,
  type ParameterTask,
  type RenderParams,
  type RubricCriterion,
} from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { defaultQuizDir } from "../quiz/sync.ts";
import { bounds, checkedValues } from "./answer-view.ts";

const base = defaultRenderParams({ dataset: { id: "synthetic:sphere?size=16" }, valueRange: [0, 255] });
const params = (patch: Partial<RenderParams>): RenderParams => ({ ...base, ...patch });
const criterion = (c: Record<string, unknown>): RubricCriterion =>
  RubricCriterionSchema.parse({ id: "c", label: "A criterion", points: 10, ...c });
const covered = new Set<string>();
const check = (c: RubricCriterion, p: RenderParams, similarity?: (m: "dvr" | "ir") => number | undefined) => {
  covered.add(c.kind);
  return checkedValues(c, p, similarity);
};

describe("what a criterion checks in an answer", () => {
  it("parameter-range: the parameter's value beside its range", () => {
    const p = params({ samplingRate: 1, lighting: { ...base.lighting, ambient: 0.21 } });
    expect(
      check(criterion({ kind: "parameter-range", parameter: "lighting.ambient", min: 0.05, max: 0.35 }), p),
    ).toEqual([{ name: "ambient", expected: "0.05-0.35", submitted: "0.21" }]);
    expect(check(criterion({ kind: "parameter-range", parameter: "samplingRate", min: 2 }), p)).toEqual([
      { name: "sampling rate", expected: "at least 2", submitted: "1" },
    ]);
    const cut = params({ cutting: { x: [0.25, 0.75], y: [0, 1], z: [0, 1] } });
    expect(check(criterion({ kind: "parameter-range", parameter: "cutting.x.width", max: 0.4 }), cut)).toEqual([
      { name: "x kept width", expected: "at most 0.4", submitted: "0.5" },
    ]);
  });

  it("cutting-box: the planes per axis and the share of the volume kept", () => {
    const c = criterion({
      kind: "cutting-box",
      mode: "enclose",
      box: { x: [0.2, 0.8], y: [0.1, 0.9], z: [0.3, 0.7] },
      maxKeptFraction: 0.5,
    });
    const p = params({ cutting: { x: [0.1, 0.9], y: [0, 1], z: [0.25, 0.75] } });
    expect(check(c, p)).toEqual([
      { name: "x kept", expected: "contains 0.2-0.8", submitted: "0.1-0.9" },
      { name: "y kept", expected: "contains 0.1-0.9", submitted: "0-1" },
      { name: "z kept", expected: "contains 0.3-0.7", submitted: "0.25-0.75" },
      { name: "volume kept", expected: "at most 50%", submitted: "40%" },
    ]);
    const away = criterion({ kind: "cutting-box", mode: "exclude", box: { x: [0, 0.5], y: [0, 1], z: [0, 1] } });
    expect(check(away, p).map((v) => v.expected)).toEqual(["excludes 0-0.5", "excludes 0-1", "excludes 0-1"]);
  });

  it("tf-color: the color at the value and its ΔE to the target", () => {
    const tf = {
      ...base.transferFunction,
      colorNodes: [
        { value: 0, color: "#ff0000" },
        { value: 1, color: "#0000ff" },
      ],
    };
    const c = criterion({ kind: "tf-color", value: 0, target: "#ff0000", fullCreditDeltaE: 10, zeroCreditDeltaE: 20 });
    expect(check(c, params({ transferFunction: tf }))).toEqual([
      { name: "color at 0", expected: "ΔE 10 or less from #ff0000 (none from ΔE 20)", submitted: "#ff0000, ΔE 0" },
    ]);
    // Halfway between red and blue the transfer function is 127.5 of 255 red and blue: shown as #800080, and
    // ΔE 0.1 from the 128 of that hex.
    const mid = criterion({ kind: "tf-color", value: 0.5, target: "#800080" });
    expect(check(mid, params({ transferFunction: tf }))[0]!.submitted).toBe("#800080, ΔE 0.1");
  });

  it("tf-opacity: the statistic over the range", () => {
    const tf = {
      ...base.transferFunction,
      opacityNodes: [
        { value: 0, opacity: 0 },
        { value: 1, opacity: 1 },
      ],
    };
    const p = params({ transferFunction: tf });
    expect(check(criterion({ kind: "tf-opacity", from: 0.2, to: 0.4, statistic: "max", min: 0.5 }), p)).toEqual([
      { name: "highest opacity over 0.2-0.4", expected: "at least 0.5", submitted: "0.4" },
    ]);
    expect(check(criterion({ kind: "tf-opacity", from: 0.2, to: 0.4, statistic: "mean", max: 0.1 }), p)).toEqual([
      { name: "average opacity over 0.2-0.4", expected: "at most 0.1", submitted: "0.3" },
    ]);
  });

  it("view-range: the scale, or the camera's distance in radii (2 / scale when centered)", () => {
    const p = params({ view: { ...base.view, scale: 2 } });
    expect(check(criterion({ kind: "view-range", measure: "scale", min: 1, max: 3 }), p)).toEqual([
      { name: "view scale", expected: "1-3", submitted: "2" },
    ]);
    expect(check(criterion({ kind: "view-range", measure: "distance", max: 1.5 }), p)).toEqual([
      { name: "camera distance (radii)", expected: "at most 1.5", submitted: "1" },
    ]);
  });

  it("view-direction: the angle between the turned axis and the screen direction", () => {
    const p = params({ view: { ...base.view, rotation: [0, 0, 0, 1] } });
    expect(check(criterion({ kind: "view-direction", volumeAxis: "+y", screen: "up", maxAngleDeg: 20 }), p)).toEqual([
      { name: "+y axis from up", expected: "at most 20°", submitted: "0°" },
    ]);
    expect(check(criterion({ kind: "view-direction", volumeAxis: "+z", screen: "up" }), p)[0]!.submitted).toBe("90°");
  });

  it("lighting-on: whether lighting is on, and the diffuse light where it needs some", () => {
    const off = params({ lighting: { ...base.lighting, enabled: false, diffuse: 0.3 } });
    expect(check(criterion({ kind: "lighting-on", minDiffuse: 0.5 }), off)).toEqual([
      { name: "lighting", expected: "on", submitted: "off" },
      { name: "diffuse", expected: "at least 0.5", submitted: "0.3" },
    ]);
    const on = params({ lighting: { ...base.lighting, enabled: true } });
    expect(check(criterion({ kind: "lighting-on" }), on)).toEqual([
      { name: "lighting", expected: "on", submitted: "on" },
    ]);
  });

  it("image-ssim: the grader's similarity in the criterion's mode, or that it was not measured", () => {
    const c = criterion({ kind: "image-ssim", mode: "dvr", fullCreditAt: 0.9, zeroCreditAt: 0.5 });
    expect(check(c, base, (m) => (m === "dvr" ? 0.8123 : undefined))).toEqual([
      { name: "similarity (DVR)", expected: "full from 0.9, none at 0.5", submitted: "0.81" },
    ]);
    const ir = criterion({ kind: "image-ssim", mode: "ir" });
    expect(check(ir, base, (m) => (m === "dvr" ? 0.8 : undefined))[0]!.submitted).toBe("not measured yet");
  });

  it("manual: nothing to show, a person judges the rendering", () => {
    expect(check(criterion({ kind: "manual", guidance: "Natural colors." }), base)).toEqual([]);
  });

  it("covers every rubric kind", () => {
    const kinds = RubricCriterionSchema.options.map((o) => o.shape.kind.value);
    expect([...covered].sort()).toEqual([...kinds].sort());
  });

  it("says ranges in words", () => {
    expect([bounds(0.05, 0.35), bounds(2, undefined), bounds(undefined, 0.4)]).toEqual([
      "0.05-0.35",
      "at least 2",
      "at most 0.4",
    ]);
  });
});

describe("the mode a parameter task is worked in", () => {
  const quiz = parseQuizYaml(
    readFileSync(`${defaultQuizDir}volumevisual-paper.yaml`, "utf8"),
    "quizzes/volumevisual-paper.yaml",
  );
  const task = (id: string) => quiz.questions.find((q) => q.id === id) as ParameterTask;

  it("is DVR for Q12 and Q18, whose reference images are isosurfaces", () => {
    expect([task("q12").referenceImage, task("q18").referenceImage]).toEqual(["ir", "ir"]);
    expect([taskMode(task("q12")), taskMode(task("q18"))]).toEqual(["dvr", "dvr"]);
  });

  it("is the panel's mode for a task without an image criterion, DVR where the panel switches", () => {
    const q18 = task("q18");
    expect(taskMode({ ...q18, scene: { ...q18.scene, panel: "ir" } })).toBe("ir");
    expect(taskMode({ scene: { panel: "switch" } })).toBe("dvr");
  });
});
