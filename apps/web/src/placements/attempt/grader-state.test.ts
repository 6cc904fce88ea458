import type { GradingJobView, QuestionScore } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { graderBusy, graderState, joinWords, scoreSummary, scoredBy } from "./grader-state.ts";

const job = (patch: Partial<GradingJobView> = {}): GradingJobView => ({
  id: "00000000-0000-4000-8000-0000000000aa",
  state: "queued",
  reason: null,
  detail: null,
  tries: 0,
  maxTries: 3,
  createdAt: "2026-03-02T10:00:00.000Z",
  finishedAt: null,
  ...patch,
});

const score = (patch: Partial<QuestionScore> = {}): QuestionScore => ({
  questionId: "q6",
  status: "pending",
  points: null,
  maxPoints: 100,
  source: null,
  answerVersion: 3,
  criteria: [],
  feedback: "",
  gradedBy: null,
  gradedAt: null,
  images: null,
  job: job(),
  ...patch,
});

const criterion = (label: string, pending: boolean) => ({
  id: label.toLowerCase().replace(/\W+/g, "-"),
  label,
  points: pending ? 0 : 30,
  maxPoints: 30,
  comment: "",
  pending,
});

describe("the grader's state in words", () => {
  it("waits while the job is queued or running", () => {
    expect(graderState(score())).toMatchObject({
      kind: "waiting",
      text: "Waiting for the grader",
      detail: "In the queue.",
    });
    expect(graderState(score({ job: job({ state: "running", tries: 1 }) }))).toMatchObject({
      kind: "waiting",
      detail: "Being graded now.",
    });
    expect(graderState(score({ job: job({ tries: 1, reason: "timeout" }) }))?.detail).toBe(
      "The last try failed (the rendering took too long); 1 of 3 tries used.",
    );
    expect(graderBusy(score())).toBe(true);
    expect(graderBusy(score({ job: job({ state: "done" }) }))).toBe(false);
    expect(graderBusy(undefined)).toBe(false);
  });

  it("says why grading failed, with the job to retry", () => {
    const failed = graderState(
      score({
        job: job({ state: "failed", reason: "shader-compile", detail: "ERROR: 0:12: 'x' undeclared", tries: 1 }),
      }),
    );
    expect(failed).toMatchObject({
      kind: "failed",
      text: "Grading failed: a shader did not compile — ERROR: 0:12: 'x' undeclared",
      jobId: "00000000-0000-4000-8000-0000000000aa",
    });
    expect(failed?.detail).toMatch(/^1 of 3 tries\. Another try gives the same result/);
  });

  it("names the criteria a person judges", () => {
    const one = score({ status: "needs_review", points: 60, job: job({ state: "done" }) });
    one.criteria = [criterion("Cutting planes", false), criterion("Natural colors", true)];
    expect(graderState(one)?.text).toBe("Needs review: Natural colors is judged by a person");
    one.criteria.push(criterion("Composition", true));
    expect(graderState(one)?.text).toBe("Needs review: Natural colors and Composition are judged by a person");
    expect(scoreSummary(one)).toBe("60 / 100 so far, needs review");
  });

  it("lets a person's score stand over the grader's", () => {
    const s = score({
      status: "graded",
      points: 80,
      source: "staff",
      gradedBy: { id: "00000000-0000-4000-8000-0000000000bb", displayName: "Ada" },
      job: job({ state: "failed", reason: "timeout" }),
    });
    expect(graderState(s)).toMatchObject({ kind: "person", text: "Scored by Ada" });
    expect(scoreSummary(s)).toBe("80 / 100 (by Ada)");
  });

  it("never calls a person's score staff's: it names the person, or says a person gave it", () => {
    const ada = { id: "00000000-0000-4000-8000-0000000000bb", displayName: "Ada" };
    const byAda = score({ status: "graded", points: 80, source: "staff", gradedBy: ada, job: null });
    expect([scoredBy(byAda), scoreSummary(byAda), graderState(byAda)?.text]).toEqual([
      "by Ada",
      "80 / 100 (by Ada)",
      "Scored by Ada",
    ]);
    // Only a score stored before every person's score named its author has none, nor a name in its history.
    const unknown = score({ status: "graded", points: 80, source: "staff", gradedBy: null, job: null });
    expect([scoreSummary(unknown), graderState(unknown)?.text]).toEqual([
      "80 / 100 (by a person)",
      "Scored by a person",
    ]);
    const unnamed = score({ status: "graded", points: 80, source: "staff", gradedBy: { ...ada, displayName: "" } });
    expect(scoreSummary(unnamed)).toBe("80 / 100 (by a person)");
    expect(scoredBy({ source: "grader", gradedBy: null })).toBe("by the grader");
    expect(scoredBy({ source: "auto", gradedBy: null })).toBe("at submit");
  });

  it("has nothing to say for questions the grader does not grade", () => {
    expect(graderState(score({ job: null }))).toBeNull();
    expect(graderState(undefined)).toBeNull();
    expect(graderState(score({ job: null, status: "graded", source: "auto", points: 100 }))).toBeNull();
  });

  it("sums up the score for the heading", () => {
    expect(scoreSummary(undefined)).toBe("—");
    expect(scoreSummary(score())).toBe("Waiting for the grader");
    expect(scoreSummary(score({ job: job({ state: "failed" }) }))).toBe("Grading failed");
    expect(scoreSummary(score({ job: null }))).toBe("Waiting for grading");
    expect(scoreSummary(score({ status: "graded", source: "grader", points: 72.5 }))).toBe(
      "72.5 / 100 (by the grader)",
    );
    expect(scoreSummary(score({ status: "graded", source: "auto", points: 100, job: null }))).toBe(
      "100 / 100 (at submit)",
    );
  });

  it("joins words as a sentence does", () => {
    expect(joinWords([])).toBe("");
    expect(joinWords(["A"])).toBe("A");
    expect(joinWords(["A", "B", "C"])).toBe("A, B and C");
  });
});
