// Running one question test through the real grader: every answer of the set is graded with gradeAnswer
// (grading/grade-answer.ts), the renderer and the render size students' answers get, and becomes a row of the
// table (QuestionTestResult in quiz-schema api/authoring.ts). The reference render is cached by content, so the
// set renders it once per mode. Nothing here writes a score.
import type { ParameterTask, QuestionTestResult, QuestionTestRow, RenderParams } from "@volumevisual/quiz-schema";
import { judge } from "../../grading/fairness.ts";
import { GradingFailure } from "../../grading/failures.ts";
import { gradeAnswer, type ReferenceCache, type GradingRenderer } from "../../grading/grade-answer.ts";
import type { PastAnswer } from "./past-answers.ts";
import { validitySet, type TestAnswer } from "./validity-set.ts";

export interface TestRun {
  renderer: GradingRenderer;
  references: ReferenceCache;
  size: number;
  /** Told after each answer; the worker also lets students' grading go first here. */
  progress(done: number, total: number): Promise<void>;
}

const sum = (xs: readonly number[]) => Math.round(xs.reduce((n, x) => n + x, 0) * 1000) / 1000;
export const automaticMax = (q: ParameterTask) =>
  sum(q.rubric.criteria.filter((c) => c.kind !== "manual").map((c) => c.points));
const rubricMax = (q: ParameterTask) => sum(q.rubric.criteria.map((c) => c.points));

type Graded = Omit<QuestionTestRow, "warning" | "group"> & { warning: string | null };

/** One answer graded as the grader grades a student's; an answer the grader refuses earns 0 with the reason. */
async function gradeOne(question: ParameterTask, label: string, params: RenderParams, o: TestRun): Promise<Graded> {
  const max = automaticMax(question);
  try {
    const g = await gradeAnswer(question, params, o);
    const decided = g.criteria.filter((c) => !c.pending);
    return {
      label,
      points: g.points,
      maxPoints: rubricMax(question),
      percent: max > 0 ? (100 * g.points) / max : 0,
      criteria: decided.map((c) => ({ criterionId: c.id, points: c.points, maxPoints: c.maxPoints })),
      warning: null,
    };
  } catch (err) {
    if (!(err instanceof GradingFailure) || err.reason !== "invalid-submission") throw err;
    return {
      label,
      points: 0,
      maxPoints: rubricMax(question),
      percent: 0,
      criteria: [],
      warning: err.message,
    };
  }
}

/** How many answers a validity test grades (its `total`). */
export const validityTotal = (task: ParameterTask) => validitySet(task).length;

export async function runValidity(task: ParameterTask, o: TestRun): Promise<QuestionTestResult> {
  const set: TestAnswer[] = validitySet(task);
  const graded: (Graded & TestAnswer)[] = [];
  for (const a of set) {
    graded.push({ ...a, ...(await gradeOne(a.question, a.label, a.params, o)) });
    await o.progress(graded.length, set.length);
  }
  const refused = graded.filter((g) => g.warning !== null).map((g) => `${g.label}: ${g.warning}`);
  const judged = judge(
    graded.map((g) => ({ ...g, question: g.questionKey })),
    automaticMax(task),
  );
  return {
    rows: judged.answers.map((a, i) => {
      const own = graded[i]!.warning;
      const warning = [own, a.warning].filter((w) => w !== null).join("; ");
      return {
        group: a.group,
        label: a.label,
        points: a.points,
        maxPoints: a.maxPoints,
        percent: a.percent,
        criteria: a.criteria,
        warning: warning === "" ? null : warning,
      };
    }),
    warnings: [...refused, ...judged.warnings],
    fair: judged.fair,
  };
}

/** The drafted rubric on students' answers, as a what-if: new points beside the points each answer has now. */
export async function runPastAnswers(answers: readonly PastAnswer[], o: TestRun): Promise<QuestionTestResult> {
  const rows: QuestionTestRow[] = [];
  for (const a of answers) {
    const g = await gradeOne(a.question, a.label, a.params, o);
    rows.push({ group: "past", ...g, currentPoints: a.currentPoints });
    await o.progress(rows.length, answers.length);
  }
  return {
    rows,
    warnings: rows.filter((r) => r.warning !== null).map((r) => `${r.label} cannot be graded: ${r.warning}`),
    fair: true,
  };
}
