// What each synthetic student of the demo class answers (demo-class.ts stores it through the app's own functions):
// 19 students as the paper's study, 11 who took a visualization course and 8 who did not. Choice answers are
// picked so that the real choice scoring gives each group's per-question mean and SD of the paper's Tables 3-4
// as closely as the question's reachable scores allow; text answers get a person's marks fitted the same way;
// parameter answers are the question's reference with a careful student's slips or one criterion broken, left to
// the real grader; survey ratings are fitted to each group's category means of Table 2. Everything is drawn from
// one seed, so the class is the same on every run.
import {
  mulberry32,
  scoreChoice,
  type AnswerValue,
  type MultipleChoiceQuestion,
  type ParameterTask,
  type Quiz,
  type RenderParams,
  type SingleChoiceQuestion,
  type Survey,
  type SurveyAnswers,
  type TextQuestion,
} from "@volumevisual/quiz-schema";
import { breakCriterion, perturbations } from "../grading/synthetic-answers.ts";
import { fitValues, steps } from "./demo-class-fit.ts";

export const DEMO_CLASS_SEED = 20_211_012;
export const FAMILIAR = 11;
export const NOT_FAMILIAR = 8;
export const DEMO_TAG = "VolVis-familiar";
/** The survey's background item the paper split its groups by, and its answers. */
export const BACKGROUND_ITEM = "visualization-course";

export const demoStudentName = (i: number) => `Sample student ${String(i + 1).padStart(2, "0")}`;

type Pair = readonly [mean: number, sd: number];
/** The paper's Tables 3 and 4 (percent of each question's points): [familiar, not familiar] per question. */
export const PAPER_QUESTIONS: Record<string, readonly [Pair, Pair]> = {
  q1: [
    [98.0, 6.0],
    [97.5, 6.61],
  ],
  q2: [
    [70.0, 45.83],
    [50.0, 50.0],
  ],
  q3: [
    [70.0, 24.5],
    [68.75, 34.8],
  ],
  q4: [
    [90.0, 20.0],
    [75.0, 35.36],
  ],
  q5: [
    [100.0, 0.0],
    [93.75, 16.54],
  ],
  q6: [
    [92.0, 9.8],
    [67.5, 28.17],
  ],
  q7: [
    [100.0, 0.0],
    [75.0, 43.3],
  ],
  q8: [
    [96.0, 6.63],
    [95.0, 7.07],
  ],
  q9: [
    [75.0, 25.0],
    [50.0, 0.0],
  ],
  q10: [
    [93.0, 7.81],
    [86.25, 4.84],
  ],
  q11: [
    [96.0, 12.0],
    [73.75, 33.52],
  ],
  q12: [
    [94.0, 8.0],
    [81.25, 15.36],
  ],
  q13: [
    [100.0, 0.0],
    [62.5, 48.41],
  ],
  q14: [
    [95.0, 8.06],
    [87.5, 16.39],
  ],
  q15: [
    [100.0, 0.0],
    [95.0, 8.66],
  ],
  q16: [
    [59.6, 25.02],
    [57.75, 14.29],
  ],
  q17: [
    [89.0, 15.78],
    [90.0, 14.14],
  ],
  q18: [
    [84.0, 11.14],
    [87.5, 6.61],
  ],
  q19: [
    [98.0, 6.0],
    [62.5, 48.41],
  ],
  q20: [
    [81.0, 12.21],
    [65.0, 25.98],
  ],
  q21: [
    [88.0, 29.93],
    [85.0, 32.79],
  ],
};

/** The paper's Table 2 (mean rating over respondents of their category mean): [familiar, not familiar]. */
export const PAPER_SURVEY: Record<string, readonly [Pair, Pair]> = {
  "data-sets": [
    [4.36, 0.49],
    [4.22, 0.38],
  ],
  "user-interface": [
    [4.4, 0.35],
    [4.35, 0.34],
  ],
  general: [
    [4.91, 0.19],
    [4.31, 0.56],
  ],
};

const SAMPLE_COMMENTS = [
  "Sample comment: seeing DVR and the isosurface side by side made the difference between them clear.",
  "Sample comment: the transfer function editor took a while to get used to.",
  "Sample comment: I would like a short video for each control group.",
  "Sample comment: the quiz data sets were more interesting than the study ones.",
  "Sample comment: cutting planes were the most useful control for me.",
];

export interface PlannedStudent {
  name: string;
  familiar: boolean;
  /** Every question's answer, saved as version 1. */
  answers: Map<string, AnswerValue>;
  /** The marks a person gives each text answer (of the question's points). */
  textPoints: Map<string, number>;
  /** Of a parameter task's `manual` criteria, the points a person gives (by question, by criterion). */
  manualPoints: Map<string, Map<string, number>>;
  /** How each parameter answer was made, for the command's summary ("reference", "slip: ...", "broken: ..."). */
  parameterKinds: Map<string, string>;
  survey: SurveyAnswers;
}

type Random = () => number;

/** Students ranked for one question: ability plus a little noise of the question's own, best first. */
function ranked(indices: readonly number[], ability: readonly number[], random: Random): number[] {
  const noise = new Map(indices.map((i) => [i, ability[i]! + 0.6 * (random() * 2 - 1)]));
  return [...indices].sort((a, b) => noise.get(b)! - noise.get(a)!);
}

function subsets<T>(xs: readonly T[]): T[][] {
  return Array.from({ length: 2 ** xs.length }, (_, mask) => xs.filter((_, i) => mask & (1 << i)));
}

/** Every answer of a choice question with the points it earns. */
function choiceAnswers(q: SingleChoiceQuestion | MultipleChoiceQuestion): { value: AnswerValue; points: number }[] {
  const all: AnswerValue[] =
    q.kind === "single-choice"
      ? q.options.map((o) => ({ kind: "single-choice", optionId: o.id }))
      : subsets(q.options.map((o) => o.id))
          .filter((s) => s.length > 0)
          .map((optionIds) => ({ kind: "multiple-choice", optionIds }));
  return all.map((value) => ({ value, points: scoreChoice(q, value) }));
}

/** Of the answers that earn `points`, a plausible one: the fewest options picked, then seeded. */
function answerEarning(answers: { value: AnswerValue; points: number }[], points: number, random: Random): AnswerValue {
  const size = (v: AnswerValue) => (v.kind === "multiple-choice" ? v.optionIds.length : 1);
  const earning = answers.filter((a) => Math.abs(a.points - points) < 1e-6);
  const fewest = Math.min(...earning.map((a) => size(a.value)));
  const candidates = earning.filter((a) => size(a.value) === fewest);
  return candidates[Math.floor(random() * candidates.length)]!.value;
}

function firstSentences(text: string, count: number): string {
  const sentences = text
    .replace(/\s+/g, " ")
    .trim()
    .match(/[^.!?]+[.!?]+/g) ?? [text];
  return sentences.slice(0, count).join(" ").trim();
}

/** A synthetic text answer whose length follows its marks: the question's own explanation, shortened. */
export function textAnswerFor(q: TextQuestion, points: number): string {
  const source = q.explanation ?? q.graderNotes ?? "";
  const fraction = q.points > 0 ? points / q.points : 0;
  if (fraction >= 0.85 && source) return firstSentences(source, 3);
  if (fraction >= 0.5 && source) return firstSentences(source, 1);
  return "I am not sure; I think it depends on the transfer function and the lighting.";
}

/** The reference, a slip of a careful student, one criterion broken, or the scene left as it opened. */
function parameterAnswer(
  task: ParameterTask,
  rank: number,
  familiar: boolean,
  random: Random,
): { params: RenderParams; kind: string } {
  const slips = perturbations(task);
  const breaks = task.rubric.criteria
    .filter((c) => c.kind !== "manual")
    .map((c) => breakCriterion(task, c))
    .filter((b) => !b.unlocked);
  const pick = <T>(xs: T[]) => xs[Math.floor(random() * xs.length)]!;
  // Those who did not take the course slip more often, and the weakest miss two things at once.
  const [reference, slip, broken, twice] = familiar ? [0.3, 0.7, 1, 1] : [0.15, 0.4, 0.7, 0.95];
  if (rank < reference) return { params: task.reference, kind: "reference" };
  if (rank < slip && slips.length > 0) {
    const s = pick(slips);
    return { params: s.params, kind: `slip: ${s.name}` };
  }
  if (rank < twice && breaks.length > 0) {
    const first = pick(breaks);
    if (rank < broken || breaks.length < 2) return { params: first.params, kind: `broken: ${first.name}` };
    const rest = task.rubric.criteria.filter((c) => c.kind !== "manual" && breakCriterion(task, c).name !== first.name);
    const second = rest.length > 0 ? breakCriterion({ ...task, reference: first.params }, pick(rest)) : first;
    if (second !== first && !second.unlocked)
      return { params: second.params, kind: `broken: ${first.name}; ${second.name}` };
    return { params: first.params, kind: `broken: ${first.name}` };
  }
  return { params: task.scene.initial, kind: "left as it opened" };
}

/** Integer ratings 1-5 over `k` items summing to `sum`, spread a little (a few +1/-1 pairs) so items differ. */
function ratingsWithSum(k: number, sum: number, random: Random): number[] {
  const base = Math.floor(sum / k);
  const ratings = Array.from({ length: k }, (_, i) => base + (i < sum - base * k ? 1 : 0));
  for (let i = ratings.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [ratings[i], ratings[j]] = [ratings[j]!, ratings[i]!];
  }
  for (let t = 0; t < Math.floor(k / 3); t++) {
    const i = Math.floor(random() * k);
    const j = Math.floor(random() * k);
    if (i !== j && ratings[i]! < 5 && ratings[j]! > 1 && ratings[i]! >= ratings[j]! - 1) {
      ratings[i]!++;
      ratings[j]!--;
    }
  }
  return ratings;
}

export function planDemoClass(quiz: Quiz, survey: Survey, seed = DEMO_CLASS_SEED): PlannedStudent[] {
  const random = mulberry32(seed);
  const count = FAMILIAR + NOT_FAMILIAR;
  const students: PlannedStudent[] = Array.from({ length: count }, (_, i) => ({
    name: demoStudentName(i),
    familiar: i < FAMILIAR,
    answers: new Map(),
    textPoints: new Map(),
    manualPoints: new Map(),
    parameterKinds: new Map(),
    survey: {},
  }));
  const ability = students.map(() => random() * 2 - 1);
  const groups = [
    { familiar: true, members: students.map((_, i) => i).filter((i) => i < FAMILIAR) },
    { familiar: false, members: students.map((_, i) => i).filter((i) => i >= FAMILIAR) },
  ];

  for (const q of quiz.questions) {
    const target = PAPER_QUESTIONS[q.id];
    for (const [g, group] of groups.entries()) {
      const order = ranked(group.members, ability, random);
      const [mean, sd] = target?.[g] ?? [80, 15];
      const fit = { n: order.length, mean: (mean / 100) * q.points, sd: (sd / 100) * q.points };
      if (q.kind === "single-choice" || q.kind === "multiple-choice") {
        const answers = choiceAnswers(q);
        const marks = fitValues(
          fit,
          answers.map((a) => a.points),
        );
        order.forEach((s, r) => students[s]!.answers.set(q.id, answerEarning(answers, marks[r]!, random)));
      } else if (q.kind === "text") {
        const marks = fitValues(fit, steps(q.points, q.points / 20));
        order.forEach((s, r) => {
          students[s]!.textPoints.set(q.id, marks[r]!);
          students[s]!.answers.set(q.id, { kind: "text", text: textAnswerFor(q, marks[r]!) });
        });
      } else {
        order.forEach((s, r) => {
          const made = parameterAnswer(q, r / order.length, group.familiar, random);
          students[s]!.answers.set(q.id, { kind: "parameter-task", params: made.params });
          students[s]!.parameterKinds.set(q.id, made.kind);
          const manual = new Map<string, number>();
          for (const c of q.rubric.criteria)
            if (c.kind === "manual") manual.set(c.id, r / order.length < 0.7 ? c.points : c.points / 2);
          if (manual.size > 0) students[s]!.manualPoints.set(q.id, manual);
        });
      }
    }
  }

  for (const s of students) s.survey[BACKGROUND_ITEM] = s.familiar ? "yes" : "no";
  for (const category of survey.categories) {
    const items = survey.items.filter((i) => i.category === category.id && i.kind === "likert");
    const target = PAPER_SURVEY[category.id];
    if (items.length === 0 || !target) continue;
    const k = items.length;
    for (const [g, group] of groups.entries()) {
      const order = ranked(group.members, ability, random);
      const [mean, sd] = target[g]!;
      const allowed = Array.from({ length: 4 * k + 1 }, (_, j) => (k + j) / k);
      const means = fitValues({ n: order.length, mean, sd }, allowed);
      order.forEach((s, r) => {
        const ratings = ratingsWithSum(k, Math.round(means[r]! * k), random);
        items.forEach((item, i) => (students[s]!.survey[item.id] = ratings[i]!));
      });
    }
  }
  const open = survey.items.filter((i) => i.kind === "text");
  students.forEach((s, i) => {
    for (const item of open) if (i % 2 === 0) s.survey[item.id] = SAMPLE_COMMENTS[(i / 2) % SAMPLE_COMMENTS.length]!;
  });
  return students;
}
