import { multipleChoiceFraction, type MultipleChoiceQuestion } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { moodleXml } from "./moodle-xml.ts";
import { everyKindQuiz, IMAGE_LINK, paperQuiz } from "./testing/every-kind-quiz.ts";
import { child, children, names, parseXml, xmllint, type El } from "./testing/xml.ts";

const BASE = "https://vv.example";
const XSD = "moodle-quiz.xsd";

const questionsOf = (xml: string) => children(parseXml(xml), "question");
const byIdnumber = (xml: string, id: string): El => {
  const q = questionsOf(xml).find((q) => q.children.some((c) => c.name === "idnumber" && c.text === id));
  if (!q) throw new Error(`no question ${id}`);
  return q;
};
const text = (el: El, name: string) => child(child(el, name), "text").text;

/** Every subset of n options, as lists of indexes. */
const subsets = (n: number) =>
  Array.from({ length: 2 ** n }, (_, mask) => [...Array(n).keys()].filter((i) => (mask >> i) & 1));

/** Moodle's multichoice grade: the chosen answers' fractions summed and kept within 0-100 %. */
const moodleGrade = (fractions: number[], chosen: number[]) =>
  Math.min(1, Math.max(0, chosen.reduce((s, i) => s + (fractions[i] ?? 0), 0) / 100));

describe("Moodle XML export", () => {
  it.each([
    ["the paper quiz", paperQuiz],
    ["the every-kind quiz", everyKindQuiz],
  ])("validates against our schema of Moodle XML for %s", async (_, make) => {
    expect(await xmllint(moodleXml(make(), BASE).xml, XSD)).toEqual([]);
  });

  it("has a category and one question per choice and text question, parameter tasks left out", () => {
    const quiz = everyKindQuiz();
    const out = moodleXml(quiz, BASE);
    const qs = questionsOf(out.xml);
    expect(qs.map((q) => q.attrs["type"])).toEqual([
      "category",
      "multichoice",
      "multichoice",
      "multichoice",
      "multichoice",
      "essay",
    ]);
    expect(text(qs[0]!, "category")).toBe('$course$/VolumeVisual/Every kind & field: <all> of "them"');
    expect(out.leftOut).toEqual(["task (Q6)"]);
    expect(out.xml).toContain("<!-- Left out: parameter tasks have no Moodle question type: task (Q6) -->");
    // The type attribute matches the children (our XSD cannot say so).
    for (const q of qs.slice(1)) expect(names(q).includes("single")).toBe(q.attrs["type"] === "multichoice");
  });

  it("writes a single choice question with its grade, texts as html, answers with fractions and feedback", () => {
    const q = byIdnumber(moodleXml(everyKindQuiz(), BASE).xml, "single");
    expect(names(q)).toEqual([
      "name",
      "questiontext",
      "generalfeedback",
      "defaultgrade",
      "penalty",
      "hidden",
      "idnumber",
      "single",
      "shuffleanswers",
      "answernumbering",
      "showstandardinstruction",
      "answer",
      "answer",
      "answer",
    ]);
    expect(text(q, "name")).toBe("S1");
    expect(child(q, "questiontext").attrs["format"]).toBe("html");
    expect(text(q, "questiontext")).toBe(
      `<p>Which is <strong>right</strong>? Inline math \\(a_1 &lt; b_2\\) and display:</p>\n<p>\\[\\int_0^1 x\\,dx\\]</p>\n<p><img src="${BASE}${IMAGE_LINK}" alt="the basin" /></p>`,
    );
    expect(text(q, "generalfeedback")).toBe("<p>Because \\(a\\) is.</p>");
    expect([child(q, "defaultgrade").text, child(q, "single").text, child(q, "shuffleanswers").text]).toEqual([
      "2",
      "true",
      "false",
    ]);
    const answers = children(q, "answer");
    expect(answers.map((a) => a.attrs["fraction"])).toEqual(["100", "0", "0"]);
    expect(answers.map((a) => child(a, "text").text)).toEqual([
      "<p>Right &amp; proper</p>",
      "<p>Wrong &lt;b&gt;</p>",
      "<p>Also wrong</p>",
    ]);
    expect(answers.map((a) => text(a, "feedback"))).toEqual([
      "<p>Yes: <em>exactly</em>.</p>",
      "<p>No ]]&gt; never.</p>",
      "",
    ]);
  });

  it("gives right-minus-wrong exactly: +100/C per correct answer, -100/(N-C) per incorrect one", () => {
    const quiz = everyKindQuiz();
    const source = quiz.questions.find((q) => q.id === "multi-1") as MultipleChoiceQuestion;
    const q = byIdnumber(moodleXml(quiz, BASE).xml, "multi-1");
    const fractions = children(q, "answer").map((a) => Number(a.attrs["fraction"]));
    expect(fractions).toEqual([33.33333, -50, 33.33333, -50, 33.33333]);
    expect(child(q, "single").text).toBe("false");
    const ids = source.options.map((o) => o.id);
    for (const chosen of subsets(ids.length))
      expect(moodleGrade(fractions, chosen)).toBeCloseTo(
        multipleChoiceFraction(
          "right-minus-wrong",
          ids,
          source.correct,
          chosen.map((i) => ids[i]!),
        ),
        4,
      );
  });

  it("says where Moodle cannot express the rule, and how it is exported instead", () => {
    const xml = moodleXml(everyKindQuiz(), BASE).xml;
    const all = byIdnumber(xml, "multi-2");
    expect(children(all, "answer").map((a) => Number(a.attrs["fraction"]))).toEqual([
      33.33333, -100, 33.33333, -100, 33.33333,
    ]);
    expect(xml).toContain(
      '<!-- partial credit "all-or-nothing" has no Moodle equivalent: a partly right answer earns R/C here -->',
    );
    const per = byIdnumber(xml, "multi-3");
    expect(children(per, "answer").map((a) => Number(a.attrs["fraction"]))).toEqual([
      33.33333, -50, 33.33333, -50, 33.33333,
    ]);
    expect(xml).toContain(
      '<!-- partial credit "per-option" has no Moodle equivalent: exported as right-minus-wrong -->',
    );
  });

  it("writes a text question as an essay with the grader notes and rubric items as grader information", () => {
    const q = byIdnumber(moodleXml(everyKindQuiz(), BASE).xml, "essay");
    expect(q.attrs["type"]).toBe("essay");
    expect(child(q, "defaultgrade").text).toBe("10");
    expect(text(q, "graderinfo")).toBe(
      "<p>Look for <code>two</code> points.</p>\n<ul>\n<li>5 points: Names DVR's cost</li>\n<li>-2 points: Confuses the two</li>\n</ul>",
    );
    expect(text(q, "questiontext")).toContain("<table>");
  });

  it("refuses, through the schema, an answer without its fraction (a broken export)", async () => {
    const xml = moodleXml(paperQuiz(), BASE).xml.replace(/ fraction="100"/, "");
    expect((await xmllint(xml, XSD)).length).toBe(1);
  });
});
