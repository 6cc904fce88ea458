// The shipped paper quiz splits as the paper's section 5 says: 12 of the 21 questions are data set related, 9 are
// not; six are text, eight are choice (four single, four multiple) and seven are parameter tasks.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { isDatasetRelated, QUESTION_TYPES } from "./question-types.ts";

const paper = parseQuizYaml(
  readFileSync(new URL("../../../../quizzes/volumevisual-paper.yaml", import.meta.url), "utf8"),
  "volumevisual-paper.yaml",
);

describe("question types of the shipped quiz", () => {
  it("has 12 data set related questions and 9 unrelated ones, as the paper says", () => {
    const related = paper.questions.filter(isDatasetRelated).map((q) => q.id);
    expect(related).toEqual(["q4", "q6", "q8", "q10", "q11", "q12", "q14", "q15", "q16", "q18", "q20", "q21"]);
    expect(paper.questions.length - related.length).toBe(9);
  });

  it("counts every type of the paper's Table 5", () => {
    const counts = Object.fromEntries(
      QUESTION_TYPES.map((t) => [t.type, paper.questions.filter((q) => t.includes(q)).length]),
    );
    expect(counts).toEqual({ all: 21, "data-set": 12, "non-data-set": 9, text: 6, choice: 8, parameter: 7 });
  });
});
