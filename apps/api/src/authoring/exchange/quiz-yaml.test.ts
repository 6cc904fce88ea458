import { describe, expect, it } from "vitest";
import { parse } from "yaml";
import { importQuizYaml, quizToYaml } from "./quiz-yaml.ts";
import { everyKindQuiz, paperQuiz } from "./testing/every-kind-quiz.ts";

describe("YAML export and import", () => {
  it.each([
    ["the shipped paper quiz", paperQuiz],
    ["a quiz with every kind and field", everyKindQuiz],
  ])("round-trips %s: import(export(q)) is q, and export(import(export(q))) is the same bytes", (_, make) => {
    const quiz = make();
    const text = quizToYaml(quiz);
    const back = importQuizYaml(text, "exported.yaml");
    if (!("quiz" in back)) throw new Error(JSON.stringify(back.issues));
    expect(back.quiz).toEqual(quiz);
    expect(quizToYaml(back.quiz)).toBe(text);
  });

  it("keeps every field of the every-kind quiz in the file", () => {
    const text = quizToYaml(everyKindQuiz());
    const raw = parse(text) as { questions: Record<string, unknown>[] };
    expect(raw.questions.map((q) => q["id"])).toEqual(["single", "multi-1", "multi-2", "multi-3", "essay", "task"]);
    expect((raw.questions[0]!["options"] as { feedback?: string }[]).map((o) => o.feedback)).toEqual([
      "Yes: *exactly*.",
      "No ]]> never.",
      undefined,
    ]);
    expect(raw.questions.slice(1, 4).map((q) => q["partialCredit"])).toEqual([
      "right-minus-wrong",
      "all-or-nothing",
      "per-option",
    ]);
    expect(raw.questions[4]!["rubricItems"]).toEqual([
      { points: 5, description: "Names DVR's cost", graderNote: "per frame" },
      { points: -2, description: "Confuses the two" },
    ]);
    expect((raw.questions[5]!["variants"] as { id: string }[]).map((v) => v.id)).toEqual(["low", "high"]);
    expect(
      text.startsWith("# yaml-language-server: $schema=./quiz.schema.json\nschemaVersion: 1\nid: every-kind\n"),
    ).toBe(true);
  });

  it("writes a draft that is not valid yet as it is", () => {
    const draft = { schemaVersion: 1, id: "c-x", title: "Half done", questions: [{ id: "q1", kind: "text" }] };
    const text = quizToYaml(draft);
    expect(parse(text)).toEqual(draft);
    const back = importQuizYaml(text, "half.yaml");
    expect("issues" in back && back.issues.map((i) => [i.line, i.path])).toEqual([
      [6, "questions[0].prompt"],
      [6, "questions[0].points"],
    ]);
  });

  it("reports each problem at its line", () => {
    const text = quizToYaml(paperQuiz()).replace(
      "  - id: q2\n    title: Q2\n    kind: single-choice\n    points: 100\n",
      "  - id: q2\n    title: Q2\n    kind: single-choice\n    points: -1\n",
    );
    const line = text.split("\n").findIndex((l) => l === "    points: -1") + 1;
    const back = importQuizYaml(text, "paper.yaml");
    expect("issues" in back && back.issues).toEqual([
      { line, path: "questions[1].points", message: "Too small: expected number to be >0" },
    ]);
  });

  it("reports a syntax error at its line", () => {
    const back = importQuizYaml("schemaVersion: 1\nid: a\ntitle: T\nid: b\n", "bad.yaml");
    expect("issues" in back && back.issues.map((i) => [i.line, i.path])).toEqual([[4, ""]]);
  });
});
