// The validity set of "Test this question": the answers the grader scores to show whether a drafted rubric is
// fair (grading/fairness.ts), built from the synthetic answers of grading/synthetic-answers.ts: the reference,
// each automatic criterion broken alone, a careful student's small slips, the starting state (doing nothing), and
// a few random settings of the enabled controls, seeded by the question's content so the same question always
// gives the same table. A question with variants also gets each variant's reference and starting state, judged
// against that variant's reference and rubric.
import { createHash } from "node:crypto";
import type { ParameterTask, RenderParams, TestAnswerGroup } from "@volumevisual/quiz-schema";
import { breakCriterion, perturbations, randomAnswer, seeded } from "../../grading/synthetic-answers.ts";
import { canonicalJson } from "../../quiz/load-yaml.ts";

/** Random settings per test: enough to catch a rubric that pays for anything, few enough to run in a minute. */
export const RANDOM_ANSWERS = 4;

export interface TestAnswer {
  group: TestAnswerGroup;
  label: string;
  params: RenderParams;
  /** The question it is graded as: the task, a variant of it, or a copy with a locked control enabled. */
  question: ParameterTask;
  /** Which question's reference the fairness rules compare it with ("" for the task as written). */
  questionKey: string;
  brokenCriterionId?: string;
}

/** The task as a student who drew variant `index` sees it (quiz-schema quiz/variant.ts, by index, not by seed). */
export function variantTask(task: ParameterTask, index: number): ParameterTask {
  const v = task.variants![index]!;
  const { variants: _variants, ...rest } = task;
  return { ...rest, prompt: v.prompt ?? task.prompt, reference: v.reference, rubric: v.rubric ?? task.rubric };
}

function seedOf(task: ParameterTask): number {
  return createHash("sha256").update(canonicalJson(task)).digest().readUInt32LE(0);
}

export function validitySet(task: ParameterTask, randomCount = RANDOM_ANSWERS): TestAnswer[] {
  const { variants, ...plain } = task;
  const base: ParameterTask = plain;
  const out: TestAnswer[] = [
    { group: "reference", label: "the reference", params: base.reference, question: base, questionKey: "" },
  ];
  for (const c of base.rubric.criteria) {
    if (c.kind === "manual") continue;
    const broken = breakCriterion(base, c);
    // A break that needs a locked control is graded on a copy of the task with that control enabled.
    const as = broken.unlocked
      ? { ...base, scene: { ...base.scene, controls: { ...base.scene.controls, viewing: true } } }
      : base;
    out.push({
      group: "broken",
      label: `${c.id} broken (${broken.name}${broken.unlocked ? "; a locked control" : ""})`,
      params: broken.params,
      question: as,
      questionKey: "",
      brokenCriterionId: c.id,
    });
  }
  for (const p of perturbations(base))
    out.push({ group: "perturbed", label: p.name, params: p.params, question: base, questionKey: "" });
  out.push({
    group: "start",
    label: "the starting state (nothing done)",
    params: base.scene.initial,
    question: base,
    questionKey: "",
  });
  const random = seeded(seedOf(task));
  for (let i = 0; i < randomCount; i++) {
    const r = randomAnswer(base, random, `random settings #${i + 1}`);
    out.push({ group: "random", label: r.name, params: r.params, question: base, questionKey: "" });
  }
  (variants ?? []).forEach((v, i) => {
    const vt = variantTask(task, i);
    const key = `variant:${v.id}`;
    const name = `variant ${v.label || v.id}`;
    out.push({
      group: "reference",
      label: `${name}: its reference`,
      params: vt.reference,
      question: vt,
      questionKey: key,
    });
    out.push({
      group: "start",
      label: `${name}: the starting state`,
      params: vt.scene.initial,
      question: vt,
      questionKey: key,
    });
  });
  return out;
}
