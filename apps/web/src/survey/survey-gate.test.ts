// When the quiz's start page holds the student back for the survey, and how the characters left are counted.
import type { SurveyView } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { lengthOf } from "./SurveyFields.tsx";
import { surveyStartBlocker } from "./use-survey-view.ts";

const view = (patch: Partial<SurveyView>): SurveyView => ({
  survey: { schemaVersion: 1, id: "s", title: "S", description: "", categories: [], items: [] },
  position: "before",
  required: true,
  anonymous: false,
  closesAt: null,
  responded: false,
  open: true,
  needsSubmittedAttempt: false,
  myAnswers: null,
  ...patch,
});

describe("surveyStartBlocker", () => {
  it("holds back only for a required, open, unanswered survey before the quiz", () => {
    expect(surveyStartBlocker(view({}))).toBe("Answer the survey of this quiz first: it is required before you start.");
    expect(surveyStartBlocker(view({ responded: true }))).toBeNull();
    expect(surveyStartBlocker(view({ required: false }))).toBeNull();
    expect(surveyStartBlocker(view({ position: "after" }))).toBeNull();
    // Closed: nobody could answer it any more, so it holds nobody back (as the server's startAttempt).
    expect(surveyStartBlocker(view({ open: false }))).toBeNull();
    expect(surveyStartBlocker(view({ survey: null }))).toBeNull();
    expect(surveyStartBlocker(null)).toBeNull();
  });
});

describe("lengthOf", () => {
  it("counts code points, as the server's maxLength does", () => {
    expect(lengthOf("abc")).toBe(3);
    expect(lengthOf("😀é")).toBe(2);
  });
});
