// The fairness rules of a parameter task's rubric, one module for the shipped quiz's validity suite
// (validity.int.test.ts) and for "Test this question" (authoring/question-tests/), so both judge a rubric alike.
// Each rule reads one graded synthetic answer (synthetic-answers.ts) by its group:
//   - reference: the reference earns at least 90% of the automatic points;
//   - start: doing nothing (the starting state) earns at most 70%, and at least 20 percentage points less than the
//     reference;
//   - broken: a criterion broken alone keeps at most a quarter of its points, and the others keep 80% of theirs;
//   - perturbed: a careful student's small slips keep at least 80%;
//   - random: random settings of the enabled controls earn at most 60%.
// The reference and start rules decide whether a rubric is fair (`MAIN_RULES`); the others are warnings.
import type { TestAnswerGroup } from "@volumevisual/quiz-schema";

export const FAIRNESS = {
  referenceMinPercent: 90,
  startMaxPercent: 70,
  startMarginPercent: 20,
  brokenOwnMaxFraction: 0.25,
  brokenOthersMinFraction: 0.8,
  perturbedMinPercent: 80,
  randomMaxPercent: 60,
} as const;

export type FairnessRule = "reference" | "start" | "broken" | "perturbed" | "random";
/** The rules a fair rubric never breaks. */
export const MAIN_RULES: ReadonlySet<FairnessRule> = new Set(["reference", "start"]);

export interface CriterionPoints {
  criterionId: string;
  points: number;
  maxPoints: number;
}

/** One graded answer as the rules read it: automatic criteria only (a person's criteria wait and are left out). */
export interface JudgedAnswer {
  group: TestAnswerGroup;
  label: string;
  /** Automatic points as a percent of the automatic maximum. */
  percent: number;
  criteria: readonly CriterionPoints[];
  /** For group "broken": the criterion this answer breaks. */
  brokenCriterionId?: string | undefined;
}

export interface RuleBreak {
  rule: FairnessRule;
  message: string;
}

const pct = (v: number) => `${Math.round(v * 10) / 10}%`;
const round = (v: number) => Math.round(v * 1000) / 1000;

/**
 * The rules `answer` breaks. `referencePercent` is what the reference of the same question earns (the start rule's
 * margin reads it); null when it is not known.
 */
export function ruleBreaks(answer: JudgedAnswer, referencePercent: number | null): RuleBreak[] {
  const out: RuleBreak[] = [];
  const f = FAIRNESS;
  switch (answer.group) {
    case "reference":
      if (answer.percent < f.referenceMinPercent)
        out.push({
          rule: "reference",
          message: `${answer.label} earns ${pct(answer.percent)}, under ${f.referenceMinPercent}%`,
        });
      break;
    case "start":
      if (answer.percent > f.startMaxPercent)
        out.push({
          rule: "start",
          message: `${answer.label} earns ${pct(answer.percent)}, over ${f.startMaxPercent}%`,
        });
      else if (referencePercent !== null && referencePercent - answer.percent < f.startMarginPercent)
        out.push({
          rule: "start",
          message: `${answer.label} earns ${pct(answer.percent)}, less than ${f.startMarginPercent} points under the reference's ${pct(referencePercent)}`,
        });
      break;
    case "broken": {
      const own = answer.criteria.find((c) => c.criterionId === answer.brokenCriterionId);
      if (own && own.points > f.brokenOwnMaxFraction * own.maxPoints)
        out.push({
          rule: "broken",
          message: `${answer.label} still earns ${round(own.points)} of ${own.criterionId}'s ${own.maxPoints} points (at most ${round(f.brokenOwnMaxFraction * own.maxPoints)})`,
        });
      const others = answer.criteria.filter((c) => c.criterionId !== answer.brokenCriterionId);
      const kept = others.reduce((n, c) => n + c.points, 0);
      const max = others.reduce((n, c) => n + c.maxPoints, 0);
      if (kept < f.brokenOthersMinFraction * max)
        out.push({
          rule: "broken",
          message: `${answer.label} loses points on other criteria too: they keep ${round(kept)} of ${max} (at least ${round(f.brokenOthersMinFraction * max)})`,
        });
      break;
    }
    case "perturbed":
      if (answer.percent < f.perturbedMinPercent)
        out.push({
          rule: "perturbed",
          message: `${answer.label} earns ${pct(answer.percent)}, under ${f.perturbedMinPercent}% for a small slip`,
        });
      break;
    case "random":
      if (answer.percent > f.randomMaxPercent)
        out.push({
          rule: "random",
          message: `${answer.label} earns ${pct(answer.percent)}, over ${f.randomMaxPercent}% for random settings`,
        });
      break;
    case "past":
      break;
  }
  return out;
}

export interface Judgement<A> {
  answers: (A & { warning: string | null })[];
  warnings: string[];
  fair: boolean;
}

/**
 * Judges a table of answers. Answers with the same `question` key (a variant) are judged against that key's
 * reference; a table without a reference, or whose rubric has no automatic points, is not fair.
 */
export function judge<A extends JudgedAnswer & { question?: string }>(
  answers: readonly A[],
  automaticMax: number,
): Judgement<A> {
  const references = new Map<string, number>();
  for (const a of answers) if (a.group === "reference") references.set(a.question ?? "", a.percent);
  const warnings: string[] = [];
  let fair = answers.some((a) => a.group === "reference");
  if (automaticMax <= 0) {
    warnings.push("no criterion of the rubric is scored automatically, so the grader cannot test it");
    fair = false;
  }
  const judged = answers.map((a) => {
    const breaks = ruleBreaks(a, references.get(a.question ?? "") ?? null);
    for (const b of breaks) {
      warnings.push(b.message);
      if (MAIN_RULES.has(b.rule)) fair = false;
    }
    return { ...a, warning: breaks.length > 0 ? breaks.map((b) => b.message).join("; ") : null };
  });
  return { answers: judged, warnings, fair };
}
