import {
  ANSWER_SCHEMA_VERSION,
  ParameterDistributionSchema,
  ParameterTaskSchema,
  RenderParamsSchema,
  type ParameterTask,
  type RenderParamsInput,
} from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { checkCriterion } from "../grading/criteria.ts";
import { parameterDistributions } from "./parameter-distributions.ts";

const base: RenderParamsInput = {
  schemaVersion: 1,
  dataset: { id: "synthetic" },
  transferFunction: {
    colorNodes: [
      { value: 0, color: "#000000" },
      { value: 1, color: "#ff0000" },
    ],
    opacityNodes: [{ value: 0, opacity: 0.5 }],
  },
  samplingRate: 1,
  lighting: { enabled: true, ambient: 0.2, diffuse: 0.6, specular: 0.5, shininess: 32, contrast: 0.2 },
  cutting: { x: [0, 1], y: [0, 1], z: [0, 1] },
  view: { rotation: [0, 0, 0, 1], translateX: 0, translateY: 0, scale: 1, projection: "perspective" },
  isovalue: 3,
  axes: false,
  background: "#ffffff",
};
const params = (patch: Partial<RenderParamsInput> = {}) => RenderParamsSchema.parse({ ...base, ...patch });
const answer = (patch: Partial<RenderParamsInput>) => ({ kind: "parameter-task", params: params(patch) });

const box = { x: [0.4, 0.6], y: [0.3, 0.6], z: [0.4, 0.6] } as const;

function task(panel: "dvr" | "ir" | "switch", criteria: Record<string, unknown>[]): ParameterTask {
  return ParameterTaskSchema.parse({
    id: "q18",
    kind: "parameter-task",
    prompt: "Cut the volume to show the region and color it red.",
    points: 100,
    scene: { dataset: { id: "synthetic" }, panel, initial: base },
    reference: params({
      isovalue: 2.5,
      cutting: { x: [0.3, 0.7], y: [0.2, 0.7], z: [0.3, 0.7] },
      lighting: { ...base.lighting, diffuse: 0.8 },
      transferFunction: {
        colorNodes: [
          { value: 0, color: "#000000" },
          { value: 0.5, color: "#ff0000" },
        ],
        opacityNodes: [{ value: 0, opacity: 0.5 }],
      },
    }),
    rubric: { criteria: criteria.map((c, i) => ({ id: `c${i + 1}`, label: `criterion ${i + 1}`, points: 10, ...c })) },
  });
}

const RUBRIC = [
  { kind: "parameter-range", parameter: "isovalue", min: 2, max: 3 },
  { kind: "parameter-range", parameter: "lighting.diffuse", min: 0.5 },
  { kind: "cutting-box", mode: "enclose", box },
  { kind: "tf-color", value: 0.5, target: "#ff0000", fullCreditDeltaE: 10 },
  { kind: "parameter-range", parameter: "cutting.x.width", max: 0.5 },
  // A second range on the same parameter: the first criterion's range is the one shown.
  { kind: "parameter-range", parameter: "isovalue", min: 10 },
];

const ANSWERS: unknown[] = [
  // The value JSON alone (current schema version).
  answer({ isovalue: 2, cutting: { x: [0.1, 0.9], y: [0, 1], z: [0.35, 0.65] } }),
  // A stored row with its schema version.
  {
    value: answer({
      isovalue: 5,
      lighting: { ...base.lighting, diffuse: 0.3 },
      transferFunction: {
        colorNodes: [
          { value: 0, color: "#000000" },
          { value: 0.5, color: "#00ff00" },
        ],
        opacityNodes: [{ value: 0, opacity: 0.5 }],
      },
    }),
    schemaVersion: ANSWER_SCHEMA_VERSION,
  },
  // Unreadable, or not a parameter answer: skipped.
  { kind: "parameter-task", params: { isovalue: "high" } },
  { kind: "single-choice", optionId: "a" },
  null,
  { value: { kind: "parameter-task" }, schemaVersion: ANSWER_SCHEMA_VERSION },
];

describe("parameterDistributions", () => {
  it("gives the isovalue, each constrained parameter, each cutting box and each tf color, with exact values", () => {
    const got = parameterDistributions(task("switch", RUBRIC), ANSWERS);
    expect(got).toEqual([
      {
        kind: "number",
        parameter: "isovalue",
        label: "Isovalue",
        reference: 2.5,
        accepted: { min: 2, max: 3 },
        values: [2, 5],
      },
      {
        kind: "number",
        parameter: "lighting.diffuse",
        label: "Diffuse light",
        reference: 0.8,
        accepted: { min: 0.5, max: null },
        values: [0.6, 0.3],
      },
      {
        kind: "number",
        parameter: "cutting.x.width",
        label: "Part kept along X",
        reference: 0.7 - 0.3,
        accepted: { min: null, max: 0.5 },
        values: [0.9 - 0.1, 1],
      },
      {
        kind: "cutting-box",
        criterionId: "c3",
        label: "criterion 3",
        reference: { x: [0.3, 0.7], y: [0.2, 0.7], z: [0.3, 0.7] },
        target: { box, mode: "enclose" },
        values: [
          { x: [0.1, 0.9], y: [0, 1], z: [0.35, 0.65] },
          { x: [0, 1], y: [0, 1], z: [0, 1] },
        ],
      },
      {
        kind: "tf-color",
        criterionId: "c4",
        label: "criterion 4",
        value: 0.5,
        target: "#ff0000",
        // The reference reaches pure red at 0.5; the first answer is halfway from black to red there (127.5
        // rounds to 128 = 0x80); the second reaches pure green.
        reference: "#ff0000",
        values: ["#800000", "#00ff00"],
      },
    ]);
    for (const entry of got) expect(ParameterDistributionSchema.safeParse(entry).success).toBe(true);
  });

  it("reads the transfer function at the criterion's value, as the grader does", () => {
    // Negative control: at 0.25 the first answer is #400000, so reading the wrong value would change the swatch.
    const q = task("dvr", [{ kind: "tf-color", value: 0.25, target: "#400000", fullCreditDeltaE: 1 }]);
    const [entry] = parameterDistributions(q, ANSWERS);
    expect(entry).toMatchObject({ kind: "tf-color", value: 0.25, values: ["#400000", "#008000"] });
    // The grader gives full points to exactly the answer whose swatch is the target.
    const criterion = q.rubric.criteria[0]!;
    const judged = ANSWERS.slice(0, 2).map((a) => {
      const p =
        "params" in (a as object)
          ? (a as { params: unknown }).params
          : (a as { value: { params: unknown } }).value.params;
      return checkCriterion(criterion, RenderParamsSchema.parse(p)).points;
    });
    expect(judged).toEqual([10, 0]);
  });

  it("leaves the isovalue out of a direct-volume-rendering-only task that does not grade it", () => {
    const got = parameterDistributions(task("dvr", [{ kind: "cutting-box", mode: "exclude", box }]), ANSWERS);
    expect(got.map((e) => e.kind)).toEqual(["cutting-box"]);
    const ir = parameterDistributions(task("ir", [{ kind: "cutting-box", mode: "exclude", box }]), ANSWERS);
    expect(ir[0]).toEqual({
      kind: "number",
      parameter: "isovalue",
      label: "Isovalue",
      reference: 2.5,
      accepted: null,
      values: [2, 5],
    });
  });

  it("reads a raw value with nodes out of order or colors in upper case as the schema does", () => {
    const raw = (colorNodes: { value: number; color: string }[]) => ({
      kind: "parameter-task",
      params: { ...base, transferFunction: { colorNodes, opacityNodes: [{ value: 0, opacity: 0.5 }] } },
    });
    const unsorted = raw([
      { value: 1, color: "#ff0000" },
      { value: 0, color: "#000000" },
    ]);
    const upper = raw([
      { value: 0, color: "#000000" },
      { value: 1, color: "#FF0000" },
    ]);
    const q = task("dvr", [{ kind: "tf-color", value: 0.5, target: "#ff0000" }]);
    expect(parameterDistributions(q, [unsorted, upper, answer({})])[0]).toMatchObject({
      values: ["#800000", "#800000", "#800000"],
    });
  });

  it("gives empty value lists when no answer is readable", () => {
    const got = parameterDistributions(task("switch", RUBRIC.slice(0, 1)), [null, { kind: "text", text: "x" }]);
    expect(got).toEqual([
      {
        kind: "number",
        parameter: "isovalue",
        label: "Isovalue",
        reference: 2.5,
        accepted: { min: 2, max: 3 },
        values: [],
      },
    ]);
  });
});
