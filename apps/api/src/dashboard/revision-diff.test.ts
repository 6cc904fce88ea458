import { defaultRenderParams, type AnswerValue, type RenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { allAtOnce, answerChanges, LARGE_PASTE, MANY_SETTINGS, renderParamsChanges } from "./revision-diff.ts";

const base = defaultRenderParams({ dataset: { id: "synthetic:sphere?size=16" }, valueRange: [0, 255] });
const edit = (f: (p: RenderParams) => void): RenderParams => {
  const p = structuredClone(base);
  f(p);
  return p;
};
const param = (p: RenderParams): AnswerValue => ({ kind: "parameter-task", params: p });
const text = (t: string): AnswerValue => ({ kind: "text", text: t });
/** Revisions as answerRevisions builds them: each with its changes from the one before (the first from `base`). */
const revisions = (values: AnswerValue[]) =>
  values.map((value, i) => ({ value, changes: answerChanges(values[i - 1] ?? null, value, base) }));

describe("renderParamsChanges", () => {
  it("names exactly the settings that differ, old to new", () => {
    const after = edit((p) => {
      p.lighting.diffuse = 0.9;
      p.samplingRate = 2;
      p.cutting.x = [0.25, 1];
    });
    expect(renderParamsChanges(base, after)).toEqual([
      { setting: "samplingRate", label: "Sampling rate", detail: `${base.samplingRate} → 2` },
      { setting: "lighting.diffuse", label: "Diffuse light", detail: `${base.lighting.diffuse} → 0.9` },
      { setting: "cutting.x", label: "Cutting x", detail: "[0, 1] → [0.25, 1]" },
    ]);
  });

  it("sees nothing in equal parameters, nor in a quaternion's sign or rounding noise", () => {
    const flipped = edit((p) => {
      p.view.rotation = p.view.rotation.map((x) => -x) as typeof p.view.rotation;
      p.view.scale += 1e-12;
    });
    expect(renderParamsChanges(base, structuredClone(base))).toEqual([]);
    expect(renderParamsChanges(base, flipped)).toEqual([]);
  });

  it("measures a rotation as the angle turned, and counts transfer function nodes", () => {
    const s = Math.sin(Math.PI / 8);
    const turned = edit((p) => {
      p.view.rotation = [0, s, 0, Math.cos(Math.PI / 8)];
      p.transferFunction.opacityNodes = [...p.transferFunction.opacityNodes, { value: 0.99, opacity: 0.5 }];
    });
    expect(renderParamsChanges(base, turned)).toEqual([
      {
        setting: "transferFunction.opacity",
        label: "Opacity transfer function",
        detail: `${base.transferFunction.opacityNodes.length} → ${base.transferFunction.opacityNodes.length + 1} nodes`,
      },
      { setting: "view.rotation", label: "Rotation", detail: "turned 45.0°" },
    ]);
  });
});

describe("answerChanges", () => {
  it("compares a first parameter answer with the question's start, later ones with the one before", () => {
    const first = param(edit((p) => (p.axes = !base.axes)));
    expect(answerChanges(null, first, base).map((c) => c.setting)).toEqual(["axes"]);
    expect(answerChanges(first, param(edit((p) => (p.axes = !base.axes))), base)).toEqual([]);
  });

  it("says how much text was added or removed, and which options were chosen", () => {
    expect(answerChanges(text("abc"), text("abcdef"), null)).toEqual([
      { setting: "text", label: "Text", detail: "+3 characters (6 in all)" },
    ]);
    expect(answerChanges(text("abcdef"), text("ab"), null)[0]?.detail).toBe("-4 characters (2 in all)");
    expect(
      answerChanges(
        { kind: "multiple-choice", optionIds: ["b"] },
        { kind: "multiple-choice", optionIds: ["d", "b"] },
        null,
      ),
    ).toEqual([{ setting: "choice", label: "Choice", detail: "b → b, d" }]);
  });
});

describe("allAtOnce", () => {
  const step = (i: number) =>
    edit((p) => {
      p.lighting.ambient = 0.005 + i / 100;
    });

  it("flags a parameter answer saved once, and not one with no change from the start", () => {
    expect(allAtOnce(revisions([param(step(3))]))?.rule).toBe("single-save");
    expect(allAtOnce(revisions([param(structuredClone(base))]))).toBeNull();
  });

  it(`flags a last save that changes ${MANY_SETTINGS} settings at once, and not ${MANY_SETTINGS - 1}`, () => {
    const many = (n: number) =>
      edit((p) => {
        p.lighting.ambient = 0.025; // as in step(2)
        const setters = [
          () => (p.lighting.diffuse = 0.11),
          () => (p.lighting.specular = 0.12),
          () => (p.samplingRate = 3),
          () => (p.view.scale = 1.7),
        ];
        for (let i = 0; i < n; i++) setters[i]!();
      });
    const flagged = allAtOnce(revisions([param(step(1)), param(step(2)), param(many(MANY_SETTINGS))]));
    expect(flagged).toEqual({
      rule: "many-settings-at-once",
      message:
        "The submitted answer's last save changed 4 settings at once (sampling rate, diffuse light, specular light, " +
        "scale); a save made by hand changes one or two.",
    });
    expect(allAtOnce(revisions([param(step(1)), param(step(2)), param(many(MANY_SETTINGS - 1))]))).toBeNull();
    // Many settings changed early, then one small step: the submitted answer came step by step.
    const later = many(4);
    later.axes = !later.axes;
    expect(allAtOnce(revisions([param(step(1)), param(many(4)), param(later)]))).toBeNull();
  });

  it(`flags text whose last save adds ${LARGE_PASTE} characters, and not ${LARGE_PASTE - 1}`, () => {
    const draft = "First thoughts. ";
    expect(allAtOnce(revisions([text(draft), text(draft + "x".repeat(LARGE_PASTE))]))?.rule).toBe("large-paste");
    expect(allAtOnce(revisions([text(draft), text(draft + "x".repeat(LARGE_PASTE - 1))]))).toBeNull();
    expect(allAtOnce(revisions([text("A whole answer at once.")]))).toEqual({
      rule: "single-save",
      message: "The answer was saved once, complete (23 characters): no drafts before it.",
    });
  });

  it("never flags a choice, nor an answer with no revision", () => {
    expect(allAtOnce(revisions([{ kind: "single-choice", optionId: "a" }]))).toBeNull();
    expect(allAtOnce([])).toBeNull();
  });
});
