import {
  multipleChoiceFraction,
  type MultipleChoiceQuestion,
  type SingleChoiceQuestion,
} from "@volumevisual/quiz-schema";
import { strFromU8, unzipSync } from "fflate";
import { describe, expect, it } from "vitest";
import { qtiIdentifier, qtiPackage, qtiZip } from "./qti.ts";
import { everyKindQuiz, IMAGE_LINK, paperQuiz } from "./testing/every-kind-quiz.ts";
import { child, children, names, parseXml, xmllint, type El } from "./testing/xml.ts";

const BASE = "https://vv.example";
// Our schemas of what the export writes (their headers say how they were made and why they are ours).
const ITEM_XSD = "qti-v2p1-items.xsd";
const MANIFEST_XSD = "qti-v2p1-manifest.xsd";
const MARKDOWN_CORPUS = [
  "# Heading\n\n## Sub *heading*",
  'A paragraph with **bold**, *em*, `code`, a hard  \nbreak and a [link](https://vv.example/x "title").',
  '![an image](https://vv.example/i.png "its title")',
  "3. three\n4. four",
  "- one\n- two\n  - nested",
  "> quoted\n>\n> twice",
  "```glsl\nvec4 c = texture(tf, v);\n```",
  "| left | right |\n|:-----|------:|\n| a | $x^2$ |",
  "---",
  "$$\\int_0^1 f$$",
].join("\n\n");
const TEMPLATES = "http://www.imsglobal.org/question/qti_v2p1/rptemplates";

// The standard templates' rules (QTI 2.1 rptemplates match_correct.xml and map_response.xml), to evaluate an item
// that names one the same way as one that writes its rules out.
const TEMPLATE_RULES: Record<string, string> = {
  match_correct:
    '<r><responseCondition><responseIf><match><variable identifier="RESPONSE"/><correct identifier="RESPONSE"/></match><setOutcomeValue identifier="SCORE"><baseValue baseType="float">1</baseValue></setOutcomeValue></responseIf><responseElse><setOutcomeValue identifier="SCORE"><baseValue baseType="float">0</baseValue></setOutcomeValue></responseElse></responseCondition></r>',
  map_response:
    '<r><responseCondition><responseIf><isNull><variable identifier="RESPONSE"/></isNull><setOutcomeValue identifier="SCORE"><baseValue baseType="float">0.0</baseValue></setOutcomeValue></responseIf><responseElse><setOutcomeValue identifier="SCORE"><mapResponse identifier="RESPONSE"/></setOutcomeValue></responseElse></responseCondition></r>',
};

type Value = number | string[] | null;

/**
 * Runs an item's response processing for one response (the chosen identifiers; none is NULL), for the operators the
 * export uses, and returns SCORE and FEEDBACK.
 */
function evaluate(item: El, chosen: string[]): { score: number; feedback: string[] } {
  const declaration = child(item, "responseDeclaration");
  const correct = declaration.children.find((c) => c.name === "correctResponse")?.children.map((v) => v.text) ?? [];
  const mapping = declaration.children.find((c) => c.name === "mapping");
  const response: Value = chosen.length === 0 ? null : chosen;
  const outcomes: Record<string, Value> = { SCORE: 0, FEEDBACK: null };
  const expr = (e: El): Value => {
    switch (e.name) {
      case "variable":
        return response;
      case "correct":
        return correct;
      case "baseValue":
        return e.attrs["baseType"] === "float" ? Number(e.text) : [e.text];
      case "match": {
        const [a, b] = e.children.map(expr) as [string[] | null, string[] | null];
        return a !== null && b !== null && [...a].sort().join() === [...b].sort().join() ? 1 : 0;
      }
      case "isNull":
        return expr(e.children[0]!) === null ? 1 : 0;
      case "sum":
        return e.children.map(expr).reduce<number>((s, v) => s + (v as number), 0);
      case "mapResponse": {
        if (!mapping) throw new Error("mapResponse without a mapping");
        const values = new Map(
          children(mapping, "mapEntry").map((m) => [m.attrs["mapKey"], Number(m.attrs["mappedValue"])]),
        );
        const total = (response ?? []).reduce(
          (s, id) => s + (values.get(id) ?? Number(mapping.attrs["defaultValue"])),
          0,
        );
        return Math.min(Number(mapping.attrs["upperBound"]), Math.max(Number(mapping.attrs["lowerBound"]), total));
      }
      case "multiple": {
        const all = e.children.flatMap((c) => (expr(c) as string[] | null) ?? []);
        return all.length ? all : null;
      }
      default:
        throw new Error(`operator ${e.name} is not evaluated here`);
    }
  };
  const run = (rules: El[]) => {
    for (const rule of rules) {
      if (rule.name === "setOutcomeValue") outcomes[rule.attrs["identifier"]!] = expr(rule.children[0]!);
      else if (rule.name === "responseCondition") {
        const [first, ...rest] = rule.children;
        if (expr(first!.children[0]!) === 1) run(first!.children.slice(1));
        else run(rest.find((r) => r.name === "responseElse")?.children ?? []);
      } else throw new Error(`rule ${rule.name} is not evaluated here`);
    }
  };
  const processing = item.children.find((c) => c.name === "responseProcessing");
  if (processing) {
    const template = processing.attrs["template"];
    run(template ? parseXml(TEMPLATE_RULES[template.replace(`${TEMPLATES}/`, "")]!).children : processing.children);
  }
  return { score: outcomes["SCORE"] as number, feedback: (outcomes["FEEDBACK"] as string[] | null) ?? [] };
}

const subsets = (ids: string[]) =>
  Array.from({ length: 2 ** ids.length }, (_, mask) => ids.filter((_, i) => (mask >> i) & 1));

const item = (files: Record<string, string>, id: string) => parseXml(files[`items/${id}.xml`]!);

describe("QTI 2.1 export", () => {
  it.each([
    ["the paper quiz", paperQuiz],
    ["the every-kind quiz", everyKindQuiz],
  ])("writes well-formed XML in every file of %s (libxml2)", async (_, make) => {
    const { files } = qtiPackage(make(), BASE);
    for (const [path, xml] of Object.entries(files)) expect(await xmllint(xml), path).toEqual([]);
  });

  it.each([
    ["the paper quiz", paperQuiz],
    ["the every-kind quiz", everyKindQuiz],
  ])("validates every item and the manifest of %s against our QTI 2.1 schemas (libxml2)", async (_, make) => {
    const { files } = qtiPackage(make(), BASE);
    for (const [path, xml] of Object.entries(files))
      expect(await xmllint(xml, path === "imsmanifest.xml" ? MANIFEST_XSD : ITEM_XSD), path).toEqual([]);
  });

  it("validates an item whose texts use every Markdown construct: lists, tables, code, quotes, links and images with titles", async () => {
    const quiz = everyKindQuiz();
    const single = quiz.questions[0] as SingleChoiceQuestion;
    single.prompt = MARKDOWN_CORPUS;
    single.explanation = MARKDOWN_CORPUS;
    single.options[0]!.feedback = MARKDOWN_CORPUS;
    single.options[1]!.text =
      'A [link](https://vv.example/a "its title") and ![icon](https://vv.example/i.png "t") `code`';
    const xml = qtiPackage(quiz, BASE).files["items/single.xml"]!;
    expect(await xmllint(xml, ITEM_XSD)).toEqual([]);
    expect(xml).toContain("<ol>\n<li>three</li>");
    expect(xml).toContain('<img src="https://vv.example/i.png" alt="an image" />');
    expect(xml).not.toMatch(/<(a|img)\b[^>]* title=/);
  });

  it.each([
    ["an interaction without its shuffle attribute", (xml: string) => xml.replace(' shuffle="false"', "")],
    [
      "a choice outside its interaction",
      (xml: string) =>
        xml.replace("</choiceInteraction>", '</choiceInteraction><simpleChoice identifier="z">z</simpleChoice>'),
    ],
    [
      "declarations after the body",
      (xml: string) =>
        xml.replace(/(<responseDeclaration[\s\S]*?<\/responseDeclaration>)([\s\S]*?<\/itemBody>)/, "$2$1"),
    ],
    ["an unknown cardinality", (xml: string) => xml.replace('cardinality="single"', 'cardinality="one"')],
    [
      "a link with a title",
      (xml: string) => xml.replace("<strong>right</strong>", '<a href="https://x.example" title="t">right</a>'),
    ],
    ["an ordered list with a start", (xml: string) => xml.replace("<div><p>", '<div><ol start="3"><li>x</li></ol><p>')],
    ["two choices with one identifier", (xml: string) => xml.replace('identifier="b"', 'identifier="a"')],
  ])("refuses an item with %s (negative control)", async (_, spoil) => {
    const xml = qtiPackage(everyKindQuiz(), BASE).files["items/single.xml"]!;
    const spoilt = spoil(xml);
    expect(spoilt).not.toBe(xml);
    expect((await xmllint(spoilt, ITEM_XSD)).length).toBeGreaterThan(0);
  });

  it("refuses a manifest resource of another type (negative control)", async () => {
    const manifest = qtiPackage(everyKindQuiz(), BASE).files["imsmanifest.xml"]!;
    expect(await xmllint(manifest, MANIFEST_XSD)).toEqual([]);
    expect((await xmllint(manifest.replace("imsqti_item_xmlv2p1", "imsqti_item_xmlv2p0"), MANIFEST_XSD)).length).toBe(
      1,
    );
  });

  it("lists one item resource per choice and text question, and names the parameter tasks left out", () => {
    const pkg = qtiPackage(everyKindQuiz(), BASE);
    expect(Object.keys(pkg.files)).toEqual([
      "imsmanifest.xml",
      "items/single.xml",
      "items/multi-1.xml",
      "items/multi-2.xml",
      "items/multi-3.xml",
      "items/essay.xml",
    ]);
    expect(pkg.leftOut).toEqual(["task (Q6)"]);
    const manifest = parseXml(pkg.files["imsmanifest.xml"]!);
    expect(manifest.name).toBe("manifest");
    expect(manifest.attrs["xmlns"]).toBe("http://www.imsglobal.org/xsd/imscp_v1p1");
    expect(names(manifest)).toEqual(["metadata", "organizations", "resources"]);
    const resources = children(child(manifest, "resources"), "resource");
    expect(
      resources.map((r) => [r.attrs["identifier"], r.attrs["type"], r.attrs["href"], child(r, "file").attrs["href"]]),
    ).toEqual(
      ["single", "multi-1", "multi-2", "multi-3", "essay"].map((id) => [
        `RES-${id}`,
        "imsqti_item_xmlv2p1",
        `items/${id}.xml`,
        `items/${id}.xml`,
      ]),
    );
    const general = child(child(child(manifest, "metadata"), "imsmd:lom"), "imsmd:general");
    expect(child(child(general, "imsmd:title"), "imsmd:string").text).toBe('Every kind & field: <all> of "them"');
    expect(child(child(general, "imsmd:description"), "imsmd:string").text).toBe(
      "Exported from VolumeVisual. Item scores are fractions (0 to 1) of each question's points: single: 2, multi-1: 3, " +
        "multi-2: 3, multi-3: 3, essay: 10. Left out, because QTI 2.1 has no interaction for them (parameter tasks " +
        "answered in the 3D view): task (Q6).",
    );
  });

  it("writes a single choice item: maxChoices 1, its correct response, match_correct, feedback per option", () => {
    const quiz = everyKindQuiz();
    const q = item(qtiPackage(quiz, BASE).files, "single");
    expect(q.name).toBe("assessmentItem");
    expect([
      q.attrs["xmlns"],
      q.attrs["identifier"],
      q.attrs["title"],
      q.attrs["adaptive"],
      q.attrs["timeDependent"],
    ]).toEqual(["http://www.imsglobal.org/xsd/imsqti_v2p1", "single", "S1", "false", "false"]);
    expect(names(q)).toEqual([
      "responseDeclaration",
      "outcomeDeclaration",
      "outcomeDeclaration",
      "outcomeDeclaration",
      "itemBody",
      "responseProcessing",
      "modalFeedback",
      "modalFeedback",
      "modalFeedback",
    ]);
    const declaration = child(q, "responseDeclaration");
    expect([declaration.attrs["cardinality"], declaration.attrs["baseType"]]).toEqual(["single", "identifier"]);
    expect(child(declaration, "correctResponse").children.map((v) => v.text)).toEqual(["a"]);
    const interaction = child(child(q, "itemBody"), "choiceInteraction");
    expect([
      interaction.attrs["maxChoices"],
      interaction.attrs["shuffle"],
      interaction.attrs["responseIdentifier"],
    ]).toEqual(["1", "false", "RESPONSE"]);
    expect(children(interaction, "simpleChoice").map((c) => c.attrs["identifier"])).toEqual(["a", "b", "_1c"]);
    expect(
      children(q, "modalFeedback").map((f) => [
        f.attrs["identifier"],
        f.attrs["outcomeIdentifier"],
        f.attrs["showHide"],
      ]),
    ).toEqual([
      ["a", "FEEDBACK", "show"],
      ["b", "FEEDBACK", "show"],
      ["EXPLANATION", "FEEDBACK", "show"],
    ]);
    const source = quiz.questions[0] as SingleChoiceQuestion;
    for (const o of source.options) {
      const { score, feedback } = evaluate(q, [qtiIdentifier(o.id)]);
      expect([o.id, score]).toEqual([o.id, o.id === source.correct ? 1 : 0]);
      expect(feedback).toEqual([qtiIdentifier(o.id), "EXPLANATION"]);
    }
    expect(evaluate(q, []).score).toBe(0);
  });

  it("writes the prompt as XHTML: math as \\( \\) and \\[ \\], the course image's link absolute", () => {
    const q = qtiPackage(everyKindQuiz(), BASE).files["items/single.xml"]!;
    expect(q).toContain(
      `<div><p>Which is <strong>right</strong>? Inline math \\(a_1 &lt; b_2\\) and display:</p>\n<p>\\[\\int_0^1 x\\,dx\\]</p>\n<p><img src="${BASE}${IMAGE_LINK}" alt="the basin" /></p></div>`,
    );
    expect(q).toContain('<simpleChoice identifier="b">Wrong &lt;b&gt;</simpleChoice>');
  });

  it.each([
    ["multi-1", "right-minus-wrong", `${TEMPLATES}/map_response`],
    ["multi-2", "all-or-nothing", null],
    ["multi-3", "per-option", null],
  ] as const)("scores %s (%s) as our rule does, for every possible answer", (id, rule, template) => {
    const quiz = everyKindQuiz();
    const source = quiz.questions.find((q) => q.id === id) as MultipleChoiceQuestion;
    const q = item(qtiPackage(quiz, BASE).files, id);
    expect(child(child(q, "itemBody"), "choiceInteraction").attrs["maxChoices"]).toBe("0");
    expect(child(q, "responseDeclaration").attrs["cardinality"]).toBe("multiple");
    // Option feedback makes the rule be written out (to set FEEDBACK too); without it the template is named.
    expect(child(q, "responseProcessing").attrs["template"]).toBeUndefined();
    const ids = source.options.map((o) => o.id);
    for (const chosen of subsets(ids))
      expect(evaluate(q, chosen).score, chosen.join(",")).toBeCloseTo(
        multipleChoiceFraction(rule, ids, source.correct, chosen),
        9,
      );
    const bare = { ...quiz, questions: [{ ...source, options: source.options.map(({ feedback: _, ...o }) => o) }] };
    const plain = item(qtiPackage(bare, BASE).files, id);
    expect(child(plain, "responseProcessing").attrs["template"]).toBe(
      template ?? (rule === "all-or-nothing" ? `${TEMPLATES}/match_correct` : undefined),
    );
    for (const chosen of subsets(ids))
      expect(evaluate(plain, chosen).score).toBeCloseTo(multipleChoiceFraction(rule, ids, source.correct, chosen), 9);
  });

  it("writes the right-minus-wrong mapping: +1/C per correct option, -1/(N-C) per incorrect one, within 0 and 1", () => {
    const q = item(qtiPackage(everyKindQuiz(), BASE).files, "multi-1");
    const mapping = child(child(q, "responseDeclaration"), "mapping");
    expect([mapping.attrs["lowerBound"], mapping.attrs["upperBound"], mapping.attrs["defaultValue"]]).toEqual([
      "0",
      "1",
      "0",
    ]);
    expect(children(mapping, "mapEntry").map((m) => [m.attrs["mapKey"], Number(m.attrs["mappedValue"])])).toEqual([
      ["two", 0.333333333333],
      ["three", -0.5],
      ["four", 0.333333333333],
      ["five", -0.5],
      ["six", 0.333333333333],
    ]);
  });

  it("writes a text item: extendedTextInteraction, no automatic score, grader notes and rubric items for scorers", () => {
    const q = item(qtiPackage(everyKindQuiz(), BASE).files, "essay");
    const declaration = child(q, "responseDeclaration");
    expect([declaration.attrs["cardinality"], declaration.attrs["baseType"]]).toEqual(["single", "string"]);
    const body = child(q, "itemBody");
    expect(names(body)).toEqual(["rubricBlock", "div", "extendedTextInteraction"]);
    expect(child(body, "rubricBlock").attrs["view"]).toBe("scorer");
    expect(child(body, "extendedTextInteraction").attrs["expectedLength"]).toBe("800");
    const { score, feedback } = evaluate(q, ["anything"]);
    expect([score, feedback]).toEqual([0, ["EXPLANATION"]]);
    expect(q.children.find((c) => c.name === "responseProcessing")?.children.map((c) => c.name)).toEqual([
      "setOutcomeValue",
    ]);
  });

  it("zips the package with the same files, and the same quiz gives the same bytes", () => {
    const pkg = qtiPackage(paperQuiz(), BASE);
    const zip = qtiZip(pkg);
    const files = unzipSync(zip);
    expect(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, strFromU8(v)]))).toEqual(pkg.files);
    expect(Buffer.from(qtiZip(qtiPackage(paperQuiz(), BASE))).equals(Buffer.from(zip))).toBe(true);
  });
});
