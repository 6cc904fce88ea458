// The rubric validity suite: proof that the shipped quiz's seven parameter-task rubrics order answers the way a
// fair human grader would. Each task's synthetic answers (synthetic-answers.ts) are graded by the real grader
// (headless Chromium, the default render size), and must break none of the fairness rules of fairness.ts, the same
// rules "Test this question" applies to an instructor's drafted rubric:
//   - the reference earns at least 90% of the automatic points;
//   - each criterion broken alone loses (at least three quarters of) its points and the others keep 80% of theirs;
//   - a careful student's small slips (a few degrees, a few percent, a hundredth wider) keep at least 80%;
//   - doing nothing earns at most 70%, and at least 20 points (of 100) less than the reference;
//   - random settings of the enabled controls earn at most 60%.
// A rubric that fails is fixed in the quiz file, never here. The table is written to
// test-results/grading/validity.md (and .json) for the closing note.
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import type { ParameterTask } from "@volumevisual/quiz-schema";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { loadConfig } from "../config.ts";
import { ruleBreaks, type JudgedAnswer } from "./fairness.ts";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { breakCriterion, perturbations, randomAnswer, seeded, type Submission } from "./synthetic-answers.ts";
import { ReferenceCache, gradeAnswer, type GradedAnswer } from "./grade-answer.ts";
import { createGradingRenderer, type PoolRenderer } from "./render-pool-renderer.ts";

const root = fileURLToPath(new URL("../../../../", import.meta.url));
const quiz = parseQuizYaml(
  readFileSync(join(root, "quizzes/volumevisual-paper.yaml"), "utf8"),
  "volumevisual-paper.yaml",
);
const tasks = quiz.questions.filter((q): q is ParameterTask => q.kind === "parameter-task");
const SIZE = loadConfig({}).GRADER_RENDER_SIZE;
const RANDOM_ANSWERS = 6;

let renderer: PoolRenderer;
const references = new ReferenceCache();
interface Row {
  task: string;
  answer: string;
  percent: number;
  points: number;
  detail: string;
}
const rows: Row[] = [];

beforeAll(() => {
  renderer = createGradingRenderer({ size: SIZE, timeoutMs: 120_000 });
});
afterAll(async () => {
  await renderer?.close();
  const out = join(root, "test-results/grading");
  mkdirSync(out, { recursive: true });
  writeFileSync(join(out, "validity.json"), JSON.stringify(rows, null, 2));
  const lines = ["| Task | Answer | % of automatic points | Points | Criteria |", "|---|---|---|---|---|"];
  for (const r of rows) lines.push(`| ${r.task} | ${r.answer} | ${r.percent.toFixed(1)} | ${r.points} | ${r.detail} |`);
  writeFileSync(join(out, "validity.md"), `${lines.join("\n")}\n`);
});

const automaticMax = (t: ParameterTask) =>
  t.rubric.criteria.filter((c) => c.kind !== "manual").reduce((n, c) => n + c.points, 0);

async function grade(
  task: ParameterTask,
  s: Submission & { unlocked?: true },
): Promise<GradedAnswer & { percent: number }> {
  // A break that needs a locked control is graded on a copy of the task with that control enabled.
  const as = s.unlocked
    ? { ...task, scene: { ...task.scene, controls: { ...task.scene.controls, viewing: true } } }
    : task;
  const g = await gradeAnswer(as, s.params, { renderer, references, size: SIZE });
  const percent = (100 * g.points) / automaticMax(task);
  rows.push({
    task: task.id.toUpperCase(),
    answer: s.name,
    percent,
    points: g.points,
    detail: [
      ...g.criteria.filter((c) => !c.pending).map((c) => `${c.id} ${c.points}/${c.maxPoints}`),
      `similarity ${g.images.similarity?.toFixed(2) ?? "-"}`,
    ].join(", "),
  });
  return { ...g, percent };
}

/** A graded answer as the fairness rules read it. */
const judged = (
  g: GradedAnswer & { percent: number },
  group: JudgedAnswer["group"],
  label: string,
  brokenCriterionId?: string,
): JudgedAnswer => ({
  group,
  label,
  percent: g.percent,
  criteria: g.criteria
    .filter((c) => !c.pending)
    .map((c) => ({ criterionId: c.id, points: c.points, maxPoints: c.maxPoints })),
  brokenCriterionId,
});
const why = (g: GradedAnswer) => g.criteria.map((c) => `${c.id} ${c.points}/${c.maxPoints}: ${c.comment}`).join("\n");

describe.each(tasks.map((t) => [t.id, t] as const))("the rubric of %s", (_id, task) => {
  let reference: GradedAnswer & { percent: number };

  it("gives the reference at least 90% of the automatic points", async () => {
    reference = await grade(task, { name: "the reference", params: task.reference });
    expect(ruleBreaks(judged(reference, "reference", "the reference"), null), why(reference)).toEqual([]);
  });

  it.each(task.rubric.criteria.filter((c) => c.kind !== "manual").map((c) => [c.id, c] as const))(
    "takes %s's points when it alone is broken, and keeps most of the others",
    async (_c, criterion) => {
      const broken = breakCriterion(task, criterion);
      const g = await grade(task, {
        ...broken,
        name: `${criterion.id} broken (${broken.name}${broken.unlocked ? "; a locked control" : ""})`,
      });
      expect(ruleBreaks(judged(g, "broken", broken.name, criterion.id), null), why(g)).toEqual([]);
    },
  );

  it.each(perturbations(task).map((p) => [p.name, p] as const))("keeps at least 80% when %s", async (_n, p) => {
    const g = await grade(task, p);
    expect(ruleBreaks(judged(g, "perturbed", p.name), null), why(g)).toEqual([]);
  });

  it("gives doing nothing at most 70%, and at least 20 points less than the reference", async () => {
    const g = await grade(task, { name: "the initial state (nothing done)", params: task.scene.initial });
    expect(ruleBreaks(judged(g, "start", "doing nothing"), reference.percent), why(g)).toEqual([]);
  });

  it(`gives random settings of the enabled controls at most 60% (${RANDOM_ANSWERS} seeded tries)`, async () => {
    const random = seeded(task.id.charCodeAt(1) * 7919 + task.id.length);
    for (let i = 0; i < RANDOM_ANSWERS; i++) {
      const r = randomAnswer(task, random, `random settings #${i + 1}`);
      const g = await grade(task, r);
      expect(ruleBreaks(judged(g, "random", r.name), null), why(g)).toEqual([]);
    }
  });
});

// A negative control for the suite itself: an image criterion that ignored what either image covers would hand an
// empty rendering image points, and the suite must see that.
describe("the suite's negative control", () => {
  it("gives an empty rendering none of the image points", async () => {
    const q6 = tasks.find((t) => t.id === "q6")!;
    const empty = structuredClone(q6.reference);
    empty.transferFunction.opacityNodes = [
      { value: 0, opacity: 0 },
      { value: 1, opacity: 0 },
    ];
    const g = await grade(q6, { name: "an empty rendering (control)", params: empty });
    expect(g.criteria.find((c) => c.id === "image")!.points).toBe(0);
    expect(g.images.similarity).toBeLessThan(0.1);
  });
});
