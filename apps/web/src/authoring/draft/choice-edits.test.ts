import { describe, expect, it } from "vitest";
import {
  addOption,
  freeOptionId,
  moveOption,
  removeOption,
  setCorrect,
  setShuffle,
  updateOption,
  type ChoiceQuestion,
} from "./choice-edits.ts";

const multiple: ChoiceQuestion = {
  kind: "multiple-choice",
  id: "q2",
  prompt: "Which?",
  points: 2,
  options: [
    { id: "a", text: "A" },
    { id: "b", text: "B" },
    { id: "c", text: "C" },
  ],
  correct: ["a", "c"],
};
const single: ChoiceQuestion = {
  kind: "single-choice",
  id: "q1",
  prompt: "Which one?",
  points: 1,
  options: [
    { id: "a", text: "A" },
    { id: "b", text: "B" },
  ],
  correct: "b",
};

describe("choice edits keep the answer key in step", () => {
  it("renames an option among the correct ones", () => {
    expect(updateOption(multiple, 2, { id: "casing" })).toMatchObject({
      options: [{ id: "a" }, { id: "b" }, { id: "casing" }],
      correct: ["a", "casing"],
    });
    expect(updateOption(single, 1, { id: "peak" }).correct).toBe("peak");
    // Another field of an option leaves the key alone.
    expect(updateOption(single, 0, { text: "Alpha", feedback: "No." })).toMatchObject({
      options: [{ id: "a", text: "Alpha", feedback: "No." }, { id: "b" }],
      correct: "b",
    });
  });

  it("removes a removed option from the key", () => {
    expect(removeOption(multiple, 0)).toMatchObject({ options: [{ id: "b" }, { id: "c" }], correct: ["c"] });
    expect(removeOption(single, 1).correct).toBe("");
  });

  it("keeps a multiple-choice key in the options' order", () => {
    expect(moveOption(multiple, 2, 0).correct).toEqual(["c", "a"]);
    expect(setCorrect(multiple, "b", true).correct).toEqual(["a", "b", "c"]);
    expect(setCorrect(multiple, "a", false).correct).toEqual(["c"]);
    expect(setCorrect(single, "a", true).correct).toBe("a");
  });

  it("adds an option with the first free letter", () => {
    expect(addOption(multiple).options.map((o) => o.id)).toEqual(["a", "b", "c", "d"]);
    expect(freeOptionId([{ id: "a" }, { id: "c" }])).toBe("b");
    const all = Array.from({ length: 26 }, (_, i) => ({ id: String.fromCharCode(97 + i) }));
    expect(freeOptionId(all)).toBe("o27");
  });

  it("sets or drops the question's own shuffle", () => {
    expect(setShuffle(single, "on")).toMatchObject({ shuffleOptions: true });
    expect(setShuffle({ ...single, shuffleOptions: true }, "off")).toMatchObject({ shuffleOptions: false });
    expect("shuffleOptions" in setShuffle({ ...single, shuffleOptions: true }, "inherit")).toBe(false);
  });
});
