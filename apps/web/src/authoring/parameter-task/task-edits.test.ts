// The parameter task editor's edits on the drafted question, with the schema's own verdict where it matters: a
// task with one variant added from the workspace is valid (the question's reference became v1), moving to another
// data set leaves nothing of the old one behind, and removing the last variant leaves a task without variants.
import { defaultRenderParams, QuizSchema, type RenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import {
  nextVariantId,
  PAPER_CONTROLS,
  showsParams,
  withControls,
  withDataset,
  withReference,
  withStartingState,
  withVariantAdded,
  withVariantPrompt,
  withVariantRemoved,
  type Task,
} from "./task-edits.ts";

const engine = defaultRenderParams({ dataset: { id: "engine" }, valueRange: [0, 255] });
const at = (isovalue: number): RenderParams => ({ ...engine, isovalue });

const task: Task = {
  id: "t1",
  kind: "parameter-task",
  prompt: "Show the engine's cylinders.",
  points: 10,
  referenceImage: "dvr",
  reference: at(0.5),
  scene: { dataset: { id: "engine" }, panel: "dvr", controls: {}, initial: engine },
  rubric: {
    criteria: [
      { id: "iso", kind: "parameter-range", label: "The isovalue", points: 10, parameter: "isovalue", min: 0.4 },
    ],
  },
};

const quizWith = (q: Task) => QuizSchema.safeParse({ schemaVersion: 1, id: "c-test", title: "T", questions: [q] });

describe("parameter task edits", () => {
  it("takes the workspace's settings as the reference or the starting state, without touching the rest", () => {
    const r = withReference(task, at(0.7));
    expect(r.reference).toEqual(at(0.7));
    expect(r.scene).toBe(task.scene);
    const s = withStartingState(task, at(0.2));
    expect(s.scene.initial).toEqual(at(0.2));
    expect(s.reference).toEqual(at(0.5));
    expect(task.scene.initial).toEqual(engine);
  });

  it("tells whether the workspace shows drafted settings, whatever their key order", () => {
    const reordered = Object.fromEntries(Object.entries(at(0.5)).reverse());
    expect(showsParams(at(0.5), reordered)).toBe(true);
    expect(showsParams(at(0.5), at(0.51))).toBe(false);
    expect(showsParams(null, at(0.5))).toBe(false);
    expect(showsParams(at(0.5), { nonsense: true })).toBe(false);
  });

  it("adds the first variant with the question's reference as v1, and the result is valid", () => {
    expect(quizWith(task).success).toBe(true);
    const one = withVariantAdded(task, at(0.6));
    expect(one.variants?.map((v) => [v.id, v.reference.isovalue, v.label])).toEqual([
      ["v1", 0.5, "the question's reference"],
      ["v2", 0.6, ""],
    ]);
    expect(quizWith(one).success).toBe(true);
    const two = withVariantAdded(one, at(0.65));
    expect(two.variants?.map((v) => v.id)).toEqual(["v1", "v2", "v3"]);
    expect(nextVariantId([{ id: "v1" }, { id: "v3" }])).toBe("v2");
  });

  it("removes variants, and the key itself with the last one", () => {
    const two = withVariantAdded(task, at(0.6));
    const one = withVariantRemoved(two, 0);
    expect(one.variants?.map((v) => v.id)).toEqual(["v2"]);
    // One variant alone is an issue the schema reports (at least two).
    expect(quizWith(one).success).toBe(false);
    const none = withVariantRemoved(one, 0);
    expect("variants" in none).toBe(false);
    expect(quizWith(none).success).toBe(true);
  });

  it("keeps a variant's prompt override only while it has text", () => {
    const two = withVariantAdded(task, at(0.6));
    const written = withVariantPrompt(two, 1, "Aim for 0.6.");
    expect(written.variants?.[1]?.prompt).toBe("Aim for 0.6.");
    const cleared = withVariantPrompt(written, 1, "  ");
    expect(cleared.variants && "prompt" in cleared.variants[1]!).toBe(false);
  });

  it("moves the task to another data set from its defaults and drops the old variants", () => {
    const withVariants = withVariantAdded(task, at(0.6));
    const foot = defaultRenderParams({ dataset: { id: "foot" }, valueRange: [0, 255] });
    const moved = withDataset(withVariants, foot);
    expect(moved.scene.dataset).toEqual({ id: "foot" });
    expect(moved.scene.initial).toEqual(foot);
    expect(moved.reference).toEqual(foot);
    expect("variants" in moved).toBe(false);
    expect(moved.rubric).toBe(task.rubric);
    expect(quizWith(moved).success).toBe(true);
  });

  it("sets one control group and keeps the paper's defaults for the rest", () => {
    const on = withControls(task, { transferFunction: true });
    expect(on.scene.controls).toEqual({ ...PAPER_CONTROLS, transferFunction: true });
    expect(PAPER_CONTROLS.transferFunction).toBe(false);
  });
});
