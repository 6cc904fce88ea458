import { GradingFailureReasonSchema } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { failureText, failureWords, retryAdvice, triesText } from "./failure-words.ts";

describe("grading failures in words", () => {
  it("has words for every reason the API can send", () => {
    const words = GradingFailureReasonSchema.options.map(failureWords);
    for (const w of words) expect(w).toMatch(/^[a-z]/);
    expect(new Set(words).size).toBe(words.length);
  });

  it("puts the reason and the detail in one line", () => {
    expect(failureText({ reason: "timeout", detail: "No image after 60 s." })).toBe(
      "Grading failed: the rendering took too long — No image after 60 s.",
    );
    expect(failureText({ reason: "dataset-missing", detail: "  " })).toBe(
      "Grading failed: the data set is not installed on the server",
    );
    expect(failureText({ reason: null, detail: null })).toBe("Grading failed: for a reason the grader did not record");
  });

  it("says when another try cannot help", () => {
    expect(retryAdvice("shader-compile")).toMatch(/same result/);
    expect(retryAdvice("timeout")).toMatch(/may work/);
    expect(retryAdvice(null)).toMatch(/may work/);
  });

  it("counts tries", () => {
    expect(triesText({ tries: 3, maxTries: 3 })).toBe("3 of 3 tries");
    expect(triesText({ tries: 1, maxTries: 1 })).toBe("1 of 1 try");
  });
});
