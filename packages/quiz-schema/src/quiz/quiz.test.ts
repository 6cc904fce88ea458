import { describe, expect, it } from "vitest";
import fixture from "../fixtures/quiz/v1-every-kind.json" with { type: "json" };
import { QuizSchema, type QuizInput } from "./quiz.ts";

const clone = (): QuizInput => JSON.parse(JSON.stringify(fixture)) as QuizInput;
const issues = (input: unknown) => {
  const r = QuizSchema.safeParse(input);
  return r.success ? [] : r.error.issues.map((i) => `${i.path.join(".")}: ${i.message}`);
};

describe("QuizSchema", () => {
  it("round-trips: parse, serialize, parse again gives the same quiz", () => {
    const once = QuizSchema.parse(fixture);
    const twice = QuizSchema.parse(JSON.parse(JSON.stringify(once)));
    expect(twice).toEqual(once);
  });

  it("fills defaults and normalizes what authors may write loosely", () => {
    const quiz = QuizSchema.parse(fixture);
    expect(quiz.description).toBe("");
    expect(quiz.settings).toMatchObject({ attemptsAllowed: 3, shuffleOptions: false, revealAnswersAfterRelease: true });
    const task = quiz.questions.find((q) => q.kind === "parameter-task");
    expect(task?.scene?.controls).toEqual({
      transferFunction: true,
      cutting: true,
      lighting: true,
      viewing: true,
      samplingRate: true,
      isovalue: true,
      axes: true,
    });
    // RenderParams' own normalization applies inside questions (sorted nodes, lowercase colors).
    expect(task?.scene?.initial.transferFunction.colorNodes.map((n) => n.color)).toEqual(["#0000ff", "#ff8000"]);
  });

  it("names the field of every cross-field mistake", () => {
    const q = clone();
    type Loose = Record<string, unknown>;
    const [single, multi, , task] = q.questions as unknown as [Loose, Loose, Loose, Loose];
    single["correct"] = "z";
    multi["correct"] = ["a", "a"];
    (multi["options"] as Loose[])[1]!["id"] = "a";
    ((task["rubric"] as { criteria: Loose[] }).criteria[0] as Loose)["points"] = 11;
    task["reference"] = { ...(task["reference"] as Loose), dataset: { id: "bonsai" } };
    ((task["scene"] as Loose)["initial"] as Loose)["dataset"] = { id: "foot" };
    q.questions.push({ ...single, correct: "b" } as unknown as (typeof q.questions)[number]);
    expect(issues(q)).toEqual([
      'questions.0.correct: "z" is not one of the options (a, b, c)',
      'questions.1.options.1.id: duplicate option id "a"',
      "questions.1.correct: lists an option twice",
      "questions.3.scene.initial.dataset: must be the scene's dataset",
      "questions.3.reference.dataset: must be the scene's dataset",
      "questions.3.rubric.criteria: criteria add up to 91 points but the question is worth 90",
      'questions.4.id: duplicate question id "single"',
    ]);
  });

  it("refuses an image criterion without a reference image, and labels that give a threshold away", () => {
    const q = clone();
    type Loose = Record<string, unknown>;
    const task = q.questions[3] as unknown as Loose;
    const criteria = (task["rubric"] as { criteria: Loose[] }).criteria;
    const image = criteria.findIndex((c) => c["kind"] === "image-ssim");
    expect(image).toBeGreaterThanOrEqual(0);
    task["referenceImage"] = "none";
    const rate = criteria.findIndex((c) => c["kind"] === "parameter-range");
    criteria[rate]!["label"] = `Sampling rate of at least ${String(criteria[rate]!["min"])}`;
    expect(issues(q)).toEqual([
      `questions.3.rubric.criteria.${rate}.label: the label gives away the threshold ${String(criteria[rate]!["min"])}; students see labels before they submit, so say what is checked, not the numbers`,
      `questions.3.rubric.criteria.${image}: criterion "${String(criteria[image]!["id"])}" compares with the reference image, so referenceImage must be dvr or ir, not none`,
    ]);
    // Numbers that are not settings of the criterion are fine.
    criteria[rate]!["label"] = "Sampling rate, as in the 2 reference images";
    task["referenceImage"] = "dvr";
    expect(issues(q)).toEqual([]);
  });

  it("rejects malformed fields with zod's own messages at their paths", () => {
    const q = clone();
    const task = q.questions[3] as { rubric: { criteria: Record<string, unknown>[] } };
    task.rubric.criteria[0] = {
      id: "x",
      kind: "parameter-range",
      label: "no bounds",
      points: 10,
      parameter: "samplingRate",
    };
    task.rubric.criteria[1] = { ...task.rubric.criteria[1], kind: "no-such-kind" };
    (q.questions[0] as { id: string }).id = "Q 1";
    const found = issues(q);
    expect(found).toContainEqual(expect.stringMatching(/^questions\.0\.id: a question id must be lowercase/));
    expect(found).toContainEqual("questions.3.rubric.criteria.0: give min, max or both, with min <= max");
    expect(found).toContainEqual(expect.stringMatching(/^questions\.3\.rubric\.criteria\.1\.kind: /));
  });

  it("accepts due dates with an offset and refuses ones without", () => {
    expect(issues({ ...clone(), settings: { dueAt: "2030-01-01T00:00:00Z" } })).toEqual([]);
    expect(issues({ ...clone(), settings: { dueAt: "next friday" } })).toEqual([
      expect.stringMatching(/^settings\.dueAt: /),
    ]);
  });
});
