// The demo class's plan: marks fitted to the paper's means and population SDs as exactly as the reachable marks
// allow, choice answers that the real choice scoring scores at those marks, and the same class on every run.
import { readFileSync } from "node:fs";
import { scoreChoice, type Question } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { parseSurveyYaml } from "../survey/load-surveys.ts";
import { fitValues, moments, steps } from "./demo-class-fit.ts";
import { BACKGROUND_ITEM, planDemoClass, type PlannedStudent } from "./demo-class-plan.ts";

const root = new URL("../../../../", import.meta.url);
const quiz = parseQuizYaml(readFileSync(new URL("quizzes/volumevisual-paper.yaml", root), "utf8"), "quiz.yaml");
const survey = parseSurveyYaml(readFileSync(new URL("surveys/volumevisual-paper.yaml", root), "utf8"), "survey.yaml");
const plan = planDemoClass(quiz, survey);
const question = (id: string) => quiz.questions.find((q) => q.id === id)!;
const familiar = plan.filter((s) => s.familiar);
const others = plan.filter((s) => !s.familiar);

function marks(students: PlannedStudent[], q: Question): number[] {
  return students.map((s) => {
    if (q.kind === "text") return s.textPoints.get(q.id)!;
    if (q.kind === "single-choice" || q.kind === "multiple-choice") return scoreChoice(q, s.answers.get(q.id));
    throw new Error("parameter tasks are left to the grader");
  });
}
const rounded = (values: number[]) => {
  const m = moments(values);
  return [Number(m.mean.toFixed(2)), Number(m.sd.toFixed(2))];
};

describe("fitting marks to a mean and a population SD", () => {
  it("replays the paper's Q2 row: 10 students scoring 100 or 0 at 70.00 ± 45.83 are seven 100s and three 0s", () => {
    expect(fitValues({ n: 10, mean: 70, sd: 45.83 }, [0, 100])).toEqual([100, 100, 100, 100, 100, 100, 100, 0, 0, 0]);
  });

  it("gives Q1's 98.00 ± 6.00 over 10 students as nine 100s and one 80 in steps of 5", () => {
    expect(fitValues({ n: 10, mean: 98, sd: 6 }, steps(100, 5))).toEqual([
      100, 100, 100, 100, 100, 100, 100, 100, 100, 80,
    ]);
  });

  it("keeps every value one of the allowed ones", () => {
    const values = fitValues({ n: 8, mean: 57.75, sd: 14.29 }, [0, 100 / 3, 200 / 3, 100]);
    expect(values.every((v) => [0, 100 / 3, 200 / 3, 100].includes(v))).toBe(true);
    expect(rounded(values)).toEqual([58.33, 14.43]);
  });
});

describe("the demo class plan", () => {
  it("has 19 students, 11 who took a visualization course (their survey says yes) and 8 who did not", () => {
    expect(plan.map((s) => s.name)).toEqual(
      Array.from({ length: 19 }, (_, i) => `Sample student ${String(i + 1).padStart(2, "0")}`),
    );
    expect(familiar.map((s) => s.survey[BACKGROUND_ITEM])).toEqual(Array(11).fill("yes"));
    expect(others.map((s) => s.survey[BACKGROUND_ITEM])).toEqual(Array(8).fill("no"));
    for (const s of plan) expect([...s.answers.keys()].sort()).toEqual(quiz.questions.map((q) => q.id).sort());
  });

  it("scores the choice questions, by the real choice scoring, at the paper's means where they are reachable", () => {
    // Table 3-4 rows the marks 0/100 (single choice) or thirds (right minus wrong of three) can give exactly.
    expect(rounded(marks(others, question("q2")))).toEqual([50, 50]);
    expect(rounded(marks(others, question("q7")))).toEqual([75, 43.3]);
    expect(rounded(marks(others, question("q13")))).toEqual([62.5, 48.41]);
    expect(rounded(marks(familiar, question("q5")))).toEqual([100, 0]);
    // 70.00 of 11 students is not reachable with 0 or 100: 8 of 11 (72.73) is the nearest.
    expect(rounded(marks(familiar, question("q2")))).toEqual([72.73, 44.54]);
    expect(rounded(marks(familiar, question("q16")))).toEqual([60.61, 23.86]);
  });

  it("gives text answers a person's marks in steps of 5 near the paper's", () => {
    expect(rounded(marks(others, question("q4")))).toEqual([75, 35.27]);
    expect(rounded(marks(others, question("q21")))).toEqual([85, 32.79]);
    expect(marks(plan, question("q17")).every((m) => m % 5 === 0)).toBe(true);
  });

  it("rates the survey so that each group's category means are the paper's Table 2", () => {
    const category = (students: PlannedStudent[], id: string) => {
      const items = survey.items.filter((i) => i.category === id && i.kind === "likert");
      return rounded(students.map((s) => items.reduce((n, i) => n + (s.survey[i.id] as number), 0) / items.length));
    };
    expect(category(familiar, "general")).toEqual([4.91, 0.19]);
    expect(category(others, "general")).toEqual([4.31, 0.56]);
    expect(category(familiar, "user-interface")).toEqual([4.4, 0.35]);
    expect(category(others, "data-sets")).toEqual([4.22, 0.38]);
    for (const s of plan)
      for (const item of survey.items.filter((i) => i.kind === "likert"))
        expect([1, 2, 3, 4, 5]).toContain(s.survey[item.id]);
  });

  it("answers parameter tasks with the reference, a slip or a broken criterion, and is the same on every run", () => {
    const kinds = plan.map((s) => s.parameterKinds.get("q18")!);
    // The best 4 of 11 (ranks below 0.3) and the best 2 of 8 (below 0.15) hand in the reference itself.
    expect(kinds.filter((k) => k === "reference").length).toBe(6);
    expect(kinds.some((k) => k.startsWith("broken: "))).toBe(true);
    const again = planDemoClass(quiz, survey);
    expect(again.map((s) => JSON.stringify([...s.answers]))).toEqual(plan.map((s) => JSON.stringify([...s.answers])));
  });
});
