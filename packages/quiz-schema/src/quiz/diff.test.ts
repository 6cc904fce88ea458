import { describe, expect, it } from "vitest";
import fixture from "../fixtures/quiz/v1-every-kind.json" with { type: "json" };
import { diffQuizzes, shortText } from "./diff.ts";
import { QuizSchema, type Quiz } from "./quiz.ts";

const copy = (): unknown => JSON.parse(JSON.stringify(fixture));
const base = (): Quiz => QuizSchema.parse(copy());
type Loose = Record<string, unknown>;
const edit = (change: (q: Loose & { questions: Loose[] }) => void): Quiz => {
  const raw = copy() as Loose & { questions: Loose[] };
  change(raw);
  return QuizSchema.parse(raw);
};

describe("diffQuizzes", () => {
  it("finds nothing between equal quizzes", () => {
    expect(diffQuizzes(base(), base())).toEqual({ quiz: [], questions: [], unchanged: 4 });
  });

  it("lists the quiz's own fields, settings by name", () => {
    const b = edit((q) => {
      q["title"] = "Every kind, version 2";
      (q["settings"] as Loose)["timeLimitMinutes"] = 45;
    });
    expect(diffQuizzes(base(), b).quiz).toEqual([
      { field: "title", before: "Every kind, version 1", after: "Every kind, version 2" },
      { field: "settings.timeLimitMinutes", before: "30", after: "45" },
    ]);
  });

  it("reports an added and a removed question where they stand, and the rest unchanged", () => {
    const b = edit((q) => {
      q.questions.splice(1, 1);
      q.questions.push({ id: "extra", kind: "text", title: "Extra", prompt: "More?", points: 1 });
    });
    const d = diffQuizzes(base(), b);
    expect(d.questions.map((q) => [q.id, q.kind, q.before, q.after])).toEqual([
      ["multi", "removed", 2, null],
      ["extra", "added", null, 4],
    ]);
    expect(d.questions[1]!.label).toBe("Extra");
    expect(d.questions[1]!.fields).toEqual([
      { field: "kind", before: "(not set)", after: "text" },
      { field: "points", before: "(not set)", after: "1" },
      { field: "prompt", before: "(not set)", after: "More?" },
    ]);
    expect(d.questions[0]!.fields.map((f) => [f.field, f.after])).toEqual([
      ["kind", "(not set)"],
      ["points", "(not set)"],
      ["prompt", "(not set)"],
    ]);
    expect(d.unchanged).toBe(3);
  });

  it("says which question moved: only the one taken out of order, not those it passed", () => {
    const b = edit((q) => {
      const [task] = q.questions.splice(3, 1);
      q.questions.unshift(task!);
    });
    const d = diffQuizzes(base(), b);
    expect(d.questions).toEqual([
      { id: "task", label: "task", kind: "moved", before: 4, after: 1, moved: true, fields: [] },
    ]);
    expect(d.unchanged).toBe(3);
  });

  it("gives each changed field of a question with before and after, options and criteria by id", () => {
    const b = edit((q) => {
      const single = q.questions[0]!;
      single["prompt"] = "A new prompt";
      single["correct"] = "a";
      (single["options"] as Loose[])[2]!["text"] = "Changed option";
      const task = q.questions[3]!;
      const criteria = (task["rubric"] as { criteria: Loose[] }).criteria;
      criteria.reverse();
      const rate = criteria.find((c) => c["id"] === "rate")!;
      rate["label"] = "Sampling rate is fine enough";
    });
    const d = diffQuizzes(base(), b);
    const [single, task] = d.questions;
    expect(single!.kind).toBe("changed");
    expect(single!.fields).toEqual([
      { field: "prompt", before: expect.any(String) as string, after: "A new prompt" },
      { field: "options[c].text", before: expect.any(String) as string, after: "Changed option" },
      { field: "correct", before: "b", after: "a" },
    ]);
    expect(task!.fields.map((f) => f.field)).toEqual(["rubric.criteria[rate].label", "rubric.criteria order"]);
    expect(task!.fields[1]!.after).toBe("judge, light, up, scale, ssim, opacity, color, corner, slab, rate");
    expect(d.unchanged).toBe(2);
  });

  it("names an added and a removed option", () => {
    const b = edit((q) => {
      const options = q.questions[1]!["options"] as Loose[];
      options.splice(3, 1);
      options.push({ id: "e", text: "Fifth" });
    });
    const fields = diffQuizzes(base(), b).questions[0]!.fields;
    expect(fields.map((f) => [f.field, f.after])).toEqual([
      ["options[e]", '{"id":"e","text":"Fifth"}'],
      ["options[d]", "(not set)"],
    ]);
  });
});

describe("shortText", () => {
  it("keeps short values, flattens whitespace and cuts long ones", () => {
    expect([shortText(undefined), shortText(null), shortText(3), shortText(" a\n b ")]).toEqual([
      "(not set)",
      "none",
      "3",
      "a b",
    ]);
    expect(shortText("x".repeat(500))).toHaveLength(140);
  });
});
