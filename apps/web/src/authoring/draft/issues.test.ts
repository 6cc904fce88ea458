import { describe, expect, it } from "vitest";
import { clientIssues, describePath, fieldId, focusTarget, issuesUnder, mergeIssues } from "./issues.ts";

const quiz = {
  schemaVersion: 1,
  id: "mine",
  title: "Mine",
  questions: [
    { kind: "text", id: "q1", prompt: "Why?", points: 1 },
    {
      kind: "single-choice",
      id: "q2",
      prompt: "",
      points: 1,
      options: [
        { id: "a", text: "A" },
        { id: "b", text: "B" },
      ],
      correct: "z",
    },
  ],
};

describe("draft issues", () => {
  it("finds what QuizSchema refuses, with paths into the draft", () => {
    const issues = clientIssues(quiz);
    expect(issues.map((i) => i.path)).toEqual([
      ["questions", 1, "prompt"],
      ["questions", 1, "correct"],
    ]);
    const fixed = structuredClone(quiz);
    fixed.questions[1]!.prompt = "Which?";
    expect(clientIssues(fixed)).toEqual([
      { path: ["questions", 1, "correct"], message: '"z" is not one of the options (a, b)' },
    ]);
  });

  it("keeps the server's other issues after the client's, without repeats", () => {
    const a = { path: ["title"], message: "x" };
    const b = { path: ["questions", 0, "scene"], message: "no such data set" };
    expect(mergeIssues([a], [a, b])).toEqual([a, b]);
  });

  it("gives a question's issues relative to it", () => {
    const issues = [
      { path: ["questions", 1, "rubric", "criteria", 0, "points"], message: "m" },
      { path: ["questions", 10, "prompt"], message: "n" },
      { path: ["title"], message: "t" },
    ];
    expect(issuesUnder(issues, ["questions", 1])).toEqual([
      { path: ["rubric", "criteria", 0, "points"], message: "m" },
    ]);
  });

  it("focuses the deepest field on the page, else the nearest one above it", () => {
    const onPage = new Set([fieldId(["questions", 1, "options"]), fieldId(["questions", 1])]);
    expect(focusTarget(["questions", 1, "options", 0, "text"], (id) => onPage.has(id))).toBe(
      "draft-field-questions-1-options",
    );
    expect(focusTarget(["title"], (id) => onPage.has(id))).toBeNull();
  });

  it("says where an issue is in words", () => {
    expect(describePath(["options", 2, "text"])).toBe("option 3, text");
    expect(describePath(["rubric", "criteria", 0, "label"])).toBe("rubric, criterion 1, label");
  });
});
