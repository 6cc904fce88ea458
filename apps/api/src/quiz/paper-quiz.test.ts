// The shipped quiz (quizzes/volumevisual-paper.yaml): valid, faithful to the paper's question types, with choice
// answers that an independent computation confirms, data sets that the catalogue ships, rubrics that its own
// reference parameters satisfy and its starting parameters do not, and nothing secret in what students get.
import { readdirSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import {
  DatasetEntrySchema,
  toStudentQuiz,
  type DatasetRef,
  type ParameterTask,
  type Question,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { checkRubric } from "../grading/criteria.ts";
import { parseQuizYaml } from "./load-yaml.ts";
import { defaultQuizDir } from "./sync.ts";

const file = `${defaultQuizDir}volumevisual-paper.yaml`;
const quiz = parseQuizYaml(readFileSync(file, "utf8"), "quizzes/volumevisual-paper.yaml");
const byId = new Map(quiz.questions.map((q) => [q.id, q]));
const q = (id: string) => byId.get(id) as Question;
const tasks = quiz.questions.filter((x): x is ParameterTask => x.kind === "parameter-task");
const correctText = (id: string) => {
  const question = q(id);
  if (question.kind !== "single-choice") throw new Error(`${id} is not single choice`);
  return question.options.find((o) => o.id === question.correct)?.text ?? "";
};

function renderParamsOf(question: Question): RenderParams[] {
  return [
    ...(question.scene ? [question.scene.initial] : []),
    ...(question.kind === "parameter-task" ? [question.reference] : []),
    ...question.figures.map((f) => f.params),
  ];
}

describe("the paper's quiz", () => {
  it("has the paper's 21 questions of the paper's types (Appendix A.2)", () => {
    expect(quiz.questions.map((x) => x.id)).toEqual(Array.from({ length: 21 }, (_, i) => `q${i + 1}`));
    const ids = (kind: string) => quiz.questions.filter((x) => x.kind === kind).map((x) => x.id);
    expect(ids("text")).toEqual(["q1", "q4", "q11", "q15", "q17", "q21"]);
    expect(ids("single-choice")).toEqual(["q2", "q7", "q13", "q19"]);
    expect(ids("multiple-choice")).toEqual(["q3", "q5", "q9", "q16"]);
    expect(ids("parameter-task")).toEqual(["q6", "q8", "q10", "q12", "q14", "q18", "q20"]);
    // Twelve questions are about a data set (paper section 5.2).
    expect(quiz.questions.filter((x) => x.scene || x.figures.length > 0).map((x) => x.id)).toEqual([
      "q4",
      "q6",
      "q8",
      "q10",
      "q11",
      "q12",
      "q14",
      "q15",
      "q16",
      "q18",
      "q20",
      "q21",
    ]);
  });

  it("answers the computational choice questions as an independent computation does", () => {
    // Q2: the longest ray through a 128^3 volume is the space diagonal.
    expect(correctText("q2")).toContain(String(Math.round(128 * Math.sqrt(3))));
    // Q19: trilinear interpolation reads the 2 x 2 x 2 corners of the cell.
    expect(correctText("q19")).toBe(String(2 ** 3));
    expect(correctText("q13")).toBe("Marching cubes");
    expect(correctText("q7")).toBe("Isosurface extraction");
  });

  it("gives grader notes to every text question and an explanation to every choice question", () => {
    for (const x of quiz.questions) {
      if (x.kind === "text") expect(x.graderNotes?.length ?? 0, x.id).toBeGreaterThan(100);
      if (x.kind === "single-choice" || x.kind === "multiple-choice") expect(x.explanation, x.id).toBeDefined();
    }
  });

  it("says so, to students and in an author note, wherever a stand-in replaces the paper's data set", () => {
    const standIns = ["q4", "q8", "q10", "q14", "q18", "q20"];
    for (const id of standIns) {
      expect(q(id).authorNote, id).toMatch(/Stand-in: .* (is )?not available/);
      expect(q(id).prompt, id).toMatch(/which we do not have|that we do not have/);
    }
  });

  it("keeps the paper's Q18 rubric: 30 for the cutting planes, 30 for the color, 40 for lighting and viewing", () => {
    const q18 = q("q18") as ParameterTask;
    const by = (kinds: string[]) =>
      q18.rubric.criteria.filter((c) => kinds.includes(c.kind)).reduce((n, c) => n + c.points, 0);
    expect(by(["cutting-box"])).toBe(30);
    expect(by(["tf-color"])).toBe(30);
    expect(by(["lighting-on", "view-range", "view-direction"])).toBe(40);
  });

  it.each(tasks.map((t) => [t.id, t] as const))(
    "%s: its reference meets every criterion the parameters decide, its starting state does not",
    (_id, task) => {
      const decided = (p: RenderParams) => checkRubric(task.rubric, p).filter((c) => c.points !== null);
      const reference = decided(task.reference);
      expect(reference.length).toBeGreaterThan(0);
      for (const c of reference) expect(c.points, `${c.id}: ${c.comment}`).toBe(c.maxPoints);
      const initial = decided(task.scene.initial);
      const total = (cs: typeof initial) => cs.reduce((n, c) => n + (c.points ?? 0), 0);
      expect(total(initial)).toBeLessThan(total(reference));
    },
  );

  it("shows students nothing secret", () => {
    const student = JSON.stringify(toStudentQuiz(quiz));
    for (const key of ["correct", "rubric", "reference", "graderNotes", "authorNote", "explanation", "params", "mode"])
      expect(student).not.toContain(`"${key}":`);
    // Q21's figures must not give away which one is the isosurface.
    const q21 = toStudentQuiz(quiz).questions.find((x) => x.id === "q21");
    expect(JSON.stringify(q21?.figures)).not.toMatch(/dvr|ir\b|iso|volume/i);
  });
});

// The data set catalogue is one JSON entry per data set in datasets/catalogue/ (ARCHITECTURE.md, "Volume data and
// the data set catalogue"). Every data set the quiz uses must be in it, with the variable and value ranges the quiz
// assumes; a missing or empty catalogue fails here rather than skipping the check.
const catalogueDir = fileURLToPath(new URL("../../../../datasets/catalogue/", import.meta.url));
const catalogue = readdirSync(catalogueDir)
  .filter((f) => f.endsWith(".json"))
  .map((f) => DatasetEntrySchema.parse(JSON.parse(readFileSync(`${catalogueDir}${f}`, "utf8"))));

describe("the quiz's data sets, against datasets/catalogue", () => {
  const entries = new Map(catalogue.map((e) => [e.id, e]));

  it("reads a catalogue that ships data sets", () => {
    expect(catalogue.length).toBeGreaterThan(0);
  });

  const refs = quiz.questions.flatMap((x) => renderParamsOf(x).map((p) => [x.id, p.dataset, p] as const));

  it.each(refs.map(([id, d, p]) => [`${id} ${d.id}${d.variable ? `/${d.variable}` : ""}`, d, p] as const))(
    "%s is shipped, and its isovalue lies in the variable's range",
    (_name, d: DatasetRef, p: RenderParams) => {
      const entry = entries.get(d.id);
      expect(entry, `data set "${d.id}" is not in datasets/catalogue`).toBeDefined();
      if (!entry) return;
      const variable = entry.variables.find((v) => v.id === (d.variable ?? entry.defaultVariable));
      expect(variable, `variable ${d.variable ?? "(default)"} of ${d.id}`).toBeDefined();
      if (entry.variables.length > 1) expect(d.variable, `${d.id} has several variables: name one`).toBeDefined();
      if (variable) {
        expect(p.isovalue).toBeGreaterThanOrEqual(variable.range[0]);
        expect(p.isovalue).toBeLessThanOrEqual(variable.range[1]);
      }
    },
  );
});
