// The rubric editor's list arithmetic and new criteria: a new criterion of every kind is valid as it stands, gives
// no threshold away in its label, and, where it takes settings from the reference, the reference earns it; "make
// points match" scales to an exact sum.
import { defaultRenderParams, QuizSchema, type QuizInput, type RenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import type { DraftQuestion } from "../question-props.ts";
import { CRITERION_KINDS, freeCriterionId, newCriterion, scalePoints, sumPoints } from "./criterion-kinds.ts";

const reference: RenderParams = {
  ...defaultRenderParams({ dataset: { id: "engine" }, valueRange: [0, 255] }),
  cutting: { x: [0, 1], y: [0.2, 0.8], z: [0.38, 0.62] },
};

function quizWith(criteria: DraftQuestion<"parameter-task">["rubric"]["criteria"]): QuizInput {
  return {
    schemaVersion: 1,
    id: "t",
    title: "t",
    questions: [
      {
        kind: "parameter-task",
        id: "q1",
        prompt: "Do it.",
        points: sumPoints(criteria),
        scene: { dataset: { id: "engine" }, panel: "dvr", initial: reference },
        referenceImage: "dvr",
        reference,
        rubric: { criteria },
      },
    ],
  };
}

describe("a new criterion", () => {
  it("of every kind passes QuizSchema as it stands, label rule included", () => {
    for (const { kind, stem } of CRITERION_KINDS) {
      const c = newCriterion(kind, stem, 10, reference);
      const parsed = QuizSchema.safeParse(quizWith([c]));
      expect(parsed.success ? [] : parsed.error.issues.map((i) => `${i.path.join(".")}: ${i.message}`), kind).toEqual(
        [],
      );
    }
    expect(CRITERION_KINDS.map((k) => k.kind)).toEqual([
      "parameter-range",
      "cutting-box",
      "tf-color",
      "tf-opacity",
      "image-ssim",
      "view-range",
      "view-direction",
      "lighting-on",
      "manual",
    ]);
  });

  it("takes what it can from the reference", () => {
    expect(newCriterion("cutting-box", "cut", 30, reference)).toEqual({
      id: "cut",
      points: 30,
      kind: "cutting-box",
      label: "The cutting planes keep the feature",
      mode: "enclose",
      box: { x: [0, 1], y: [0.2, 0.8], z: [0.38, 0.62] },
      maxKeptFraction: 0.25,
    });
    expect(newCriterion("parameter-range", "range", 5, reference)).toMatchObject({
      parameter: "lighting.diffuse",
      min: Math.round((reference.lighting.diffuse - 0.1) * 1000) / 1000,
      max: Math.round((reference.lighting.diffuse + 0.1) * 1000) / 1000,
    });
  });

  it("gets an id no other criterion has", () => {
    expect(freeCriterionId([], "color")).toBe("color");
    expect(freeCriterionId(["color", "color2"], "color")).toBe("color3");
  });
});

describe("the points", () => {
  it("add up to hundredths without float error", () => {
    expect(sumPoints([{ points: 0.1 }, { points: 0.2 }])).toBe(0.3);
    expect(sumPoints([{ points: 25 }, { points: 25 }, { points: 5 }, { points: 45 }])).toBe(100);
  });

  it("scale to exactly the question's points", () => {
    expect(scalePoints([30, 30, 20, 20], 90)).toEqual([27, 27, 18, 18]);
    expect(scalePoints([1, 1, 1], 100)).toEqual([33.34, 33.33, 33.33]);
    expect(scalePoints([1, 2], 1)).toEqual([0.33, 0.67]);
    // Each keeps at least a hundredth of a point.
    expect(scalePoints([1000, 0.01, 0.01], 1)).toEqual([0.98, 0.01, 0.01]);
    expect(sumPoints(scalePoints([7, 11, 13], 10).map((points) => ({ points })))).toBe(10);
  });
});
