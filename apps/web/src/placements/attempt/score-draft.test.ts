import type { Question, QuestionScore } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { draftOf, inputOf } from "./score-draft.ts";

// Only the fields the form reads; a whole ParameterTask needs a scene and reference parameters it never looks at.
const task = {
  kind: "parameter-task",
  id: "q6",
  points: 60,
  rubric: {
    criteria: [
      { id: "color", kind: "tf-color", label: "Bone color", points: 30 },
      { id: "look", kind: "manual", label: "Natural look", points: 30, guidance: "Looks like bone." },
    ],
  },
} as unknown as Question;
const text = { kind: "text", id: "q1", points: 100 } as unknown as Question;

const graderScore: QuestionScore = {
  questionId: "q6",
  status: "needs_review",
  points: 22.5,
  maxPoints: 60,
  source: "grader",
  answerVersion: 4,
  criteria: [
    {
      id: "color",
      label: "Bone color",
      points: 22.5,
      maxPoints: 30,
      comment: "ΔE 12 from the target.",
      pending: false,
    },
    { id: "look", label: "Natural look", points: 0, maxPoints: 30, comment: "A person judges this.", pending: true },
  ],
  feedback: "",
  gradedBy: null,
  gradedAt: "2026-03-02T10:00:00.000Z",
  images: null,
  job: null,
};

describe("the score form's values", () => {
  it("starts from the grader's points and sentences, leaving a person's criterion empty", () => {
    const d = draftOf(task, graderScore);
    expect(d.criteria).toEqual({
      color: { points: "22.5", comment: "ΔE 12 from the target." },
      look: { points: "", comment: "" },
    });
    expect(d.total).toBe("22.5");
  });

  it("starts empty without a score", () => {
    expect(draftOf(task, undefined).criteria["color"]).toEqual({ points: "", comment: "" });
    expect(draftOf(text, undefined)).toEqual({ total: "", criteria: {}, feedback: "" });
  });

  it("asks for every criterion within its points", () => {
    const d = draftOf(task, graderScore);
    expect(inputOf(task, d)).toEqual({ error: '"Natural look": give 0 to 30 points.' });
    d.criteria["look"] = { points: "31", comment: "" };
    expect(inputOf(task, d)).toEqual({ error: '"Natural look": give 0 to 30 points.' });
    d.criteria["look"] = { points: "25", comment: "Convincing." };
    expect(inputOf(task, { ...d, feedback: "Well done." })).toEqual({
      input: {
        criteria: [
          { id: "color", points: 22.5, comment: "ΔE 12 from the target." },
          { id: "look", points: 25, comment: "Convincing." },
        ],
        feedback: "Well done.",
      },
    });
  });

  it("takes a total for questions without a rubric", () => {
    expect(inputOf(text, { total: "60", criteria: {}, feedback: "" })).toEqual({ input: { points: 60, feedback: "" } });
    expect(inputOf(text, { total: " ", criteria: {}, feedback: "" })).toEqual({ error: "Give 0 to 100 points." });
  });
});
