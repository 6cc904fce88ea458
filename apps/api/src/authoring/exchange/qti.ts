// A quiz's choice and text questions as a QTI 2.1 content package: imsmanifest.xml and one assessmentItem per
// question (items/<id>.xml), zipped. Parameter tasks have no QTI interaction (they are answered in the 3D view and
// graded by re-rendering), so they are left out and named in the manifest's description.
//
// Scores: an item's SCORE is the fraction of the question earned, 0 to 1 (MAXSCORE 1), because QTI's standard
// match_correct template sets 1; the points are the test's weight of the item, named in the manifest. The rules
// (quiz-schema question.ts, PartialCreditSchema), each exact:
// - single choice, and multiple choice `all-or-nothing`: match_correct (the chosen set is the correct one);
// - `right-minus-wrong` max(0, R/C - W/(N-C)): map_response, +1/C per correct option, -1/(N-C) per incorrect one,
//   bounded to [0, 1];
// - `per-option` (options judged right)/N: SCORE = (N-C)/N + mapResponse with +1/N per correct option chosen and
//   -1/N per incorrect one (an unchosen incorrect option is judged right, hence the constant);
// - text: extendedTextInteraction, no automatic score (graders' notes and rubric items in a scorer rubricBlock).
// Option feedback and the explanation are modalFeedback on a FEEDBACK outcome; where there is any, the template's
// rule is written out inline so that it can also set FEEDBACK.
import type {
  MultipleChoiceQuestion,
  Question,
  Quiz,
  SingleChoiceQuestion,
  TextQuestion,
} from "@volumevisual/quiz-schema";
import { strToU8, zipSync } from "fflate";
import { markdownToInlineXhtml, markdownToXhtml as blockXhtml, qtiXhtml } from "./markdown-xhtml.ts";
import { xmlEscape as x } from "./xml-text.ts";

const QTI_NS = "http://www.imsglobal.org/xsd/imsqti_v2p1";
const QTI_XSD = "http://www.imsglobal.org/xsd/qti/qtiv2p1/imsqti_v2p1.xsd";
const CP_NS = "http://www.imsglobal.org/xsd/imscp_v1p1";
const CP_XSD = "http://www.imsglobal.org/xsd/qti/qtiv2p1/qtiv2p1_imscpv1p2_v1p0.xsd";
const LOM_NS = "http://ltsc.ieee.org/xsd/LOM";
const LOM_XSD = "http://www.imsglobal.org/xsd/imsmd_loose_v1p3p2.xsd";
const XSI = "http://www.w3.org/2001/XMLSchema-instance";
const TEMPLATES = "http://www.imsglobal.org/question/qti_v2p1/rptemplates";
const EXPLANATION = "EXPLANATION";

const markdownToXhtml = (source: string, baseUrl: string) => qtiXhtml(blockXhtml(source, baseUrl));
const inlineXhtml = (source: string, baseUrl: string) => qtiXhtml(markdownToInlineXhtml(source, baseUrl));

/** Our slugs may start with a digit, which a QTI identifier (an XML NCName) may not. */
export const qtiIdentifier = (id: string) => (/^[A-Za-z_]/.test(id) ? id : `_${id}`);

type Choice = SingleChoiceQuestion | MultipleChoiceQuestion;
type Exported = Choice | TextQuestion;

const exportable = (q: Question): q is Exported => q.kind !== "parameter-task";

export interface QtiPackage {
  /** Path in the zip -> XML text. */
  files: Record<string, string>;
  /** Questions left out (parameter tasks), "id (title)". */
  leftOut: string[];
}

/** Twelve significant digits: 1/3 as 0.333333333333, exact enough for any sum of a question's options. */
const num = (n: number) => String(Number(n.toPrecision(12)));
const setScore = (value: string) => `<setOutcomeValue identifier="SCORE">${value}</setOutcomeValue>`;
const float = (n: number) => `<baseValue baseType="float">${num(n)}</baseValue>`;

interface Scoring {
  declaration: string;
  /** A standard template where the rule is one, used when nothing else must be set. */
  template: string | null;
  rules: string;
}

function choiceScoring(q: Choice): Scoring {
  const single = q.kind === "single-choice";
  const correct = single ? [q.correct] : q.correct;
  const values = correct.map((id) => `<value>${x(qtiIdentifier(id))}</value>`).join("");
  const head = `<responseDeclaration identifier="RESPONSE" cardinality="${single ? "single" : "multiple"}" baseType="identifier"><correctResponse>${values}</correctResponse>`;
  const matchRule =
    `<responseCondition><responseIf><match><variable identifier="RESPONSE"/><correct identifier="RESPONSE"/></match>` +
    `${setScore(float(1))}</responseIf><responseElse>${setScore(float(0))}</responseElse></responseCondition>`;
  if (single || q.partialCredit === "all-or-nothing")
    return { declaration: `${head}</responseDeclaration>`, template: `${TEMPLATES}/match_correct`, rules: matchRule };
  const n = q.options.length;
  const c = correct.length;
  const isCorrect = new Set(correct);
  const perOption = q.partialCredit === "per-option";
  const value = (id: string) =>
    perOption ? (isCorrect.has(id) ? 1 / n : -1 / n) : isCorrect.has(id) ? 1 / c : -1 / (n - c);
  const entries = q.options
    .map((o) => `<mapEntry mapKey="${x(qtiIdentifier(o.id))}" mappedValue="${num(value(o.id))}"/>`)
    .join("");
  const bounds = perOption
    ? `lowerBound="${num(-(n - c) / n)}" upperBound="${num(c / n)}"`
    : `lowerBound="0" upperBound="1"`;
  const declaration = `${head}<mapping ${bounds} defaultValue="0">${entries}</mapping></responseDeclaration>`;
  const offset = (n - c) / n;
  const rules = perOption
    ? `<responseCondition><responseIf><isNull><variable identifier="RESPONSE"/></isNull>${setScore(float(offset))}</responseIf>` +
      `<responseElse>${setScore(`<sum>${float(offset)}<mapResponse identifier="RESPONSE"/></sum>`)}</responseElse></responseCondition>`
    : `<responseCondition><responseIf><isNull><variable identifier="RESPONSE"/></isNull>${setScore(float(0))}</responseIf>` +
      `<responseElse>${setScore(`<mapResponse identifier="RESPONSE"/>`)}</responseElse></responseCondition>`;
  return { declaration, template: perOption ? null : `${TEMPLATES}/map_response`, rules };
}

function textScoring(q: TextQuestion): Scoring {
  void q;
  return {
    declaration: `<responseDeclaration identifier="RESPONSE" cardinality="single" baseType="string"/>`,
    template: null,
    rules: "",
  };
}

function scorerRubric(q: TextQuestion, baseUrl: string): string {
  const parts: string[] = [];
  if (q.graderNotes) parts.push(markdownToXhtml(q.graderNotes, baseUrl));
  if (q.rubricItems?.length)
    parts.push(
      `<ul>${q.rubricItems.map((r) => `<li>${x(`${num(r.points)} points: ${r.description}${r.graderNote ? ` (${r.graderNote})` : ""}`)}</li>`).join("")}</ul>`,
    );
  return parts.length ? `<rubricBlock view="scorer">${parts.join("")}</rubricBlock>` : "";
}

/** One assessmentItem document. */
export function qtiItem(q: Exported, baseUrl: string, shuffleDefault: boolean): string {
  const scoring = q.kind === "text" ? textScoring(q) : choiceScoring(q);
  const feedback: { id: string; xhtml: string }[] = [];
  if (q.kind !== "text")
    for (const o of q.options)
      if (o.feedback) feedback.push({ id: qtiIdentifier(o.id), xhtml: markdownToXhtml(o.feedback, baseUrl) });
  if (q.explanation) feedback.push({ id: EXPLANATION, xhtml: markdownToXhtml(q.explanation, baseUrl) });

  const outcomes =
    `<outcomeDeclaration identifier="SCORE" cardinality="single" baseType="float"><defaultValue><value>0</value></defaultValue></outcomeDeclaration>` +
    `<outcomeDeclaration identifier="MAXSCORE" cardinality="single" baseType="float"><defaultValue><value>1</value></defaultValue></outcomeDeclaration>` +
    (feedback.length ? `<outcomeDeclaration identifier="FEEDBACK" cardinality="multiple" baseType="identifier"/>` : "");

  let interaction: string;
  if (q.kind === "text") {
    interaction = `<extendedTextInteraction responseIdentifier="RESPONSE" expectedLength="${q.maxLength}"/>`;
  } else {
    const shuffle = q.shuffleOptions ?? shuffleDefault;
    const choices = q.options
      .map((o) => `<simpleChoice identifier="${x(qtiIdentifier(o.id))}">${inlineXhtml(o.text, baseUrl)}</simpleChoice>`)
      .join("");
    interaction = `<choiceInteraction responseIdentifier="RESPONSE" shuffle="${shuffle}" maxChoices="${q.kind === "single-choice" ? 1 : 0}">${choices}</choiceInteraction>`;
  }
  const body = `<itemBody>${q.kind === "text" ? scorerRubric(q, baseUrl) : ""}<div>${markdownToXhtml(q.prompt, baseUrl)}</div>${interaction}</itemBody>`;

  let processing = "";
  if (feedback.length) {
    const shown = [
      ...(q.kind === "text" ? [] : ['<variable identifier="RESPONSE"/>']),
      ...(q.explanation ? [`<baseValue baseType="identifier">${EXPLANATION}</baseValue>`] : []),
    ].join("");
    processing = `<responseProcessing>${scoring.rules}<setOutcomeValue identifier="FEEDBACK"><multiple>${shown}</multiple></setOutcomeValue></responseProcessing>`;
  } else if (scoring.template) processing = `<responseProcessing template="${scoring.template}"/>`;
  else if (scoring.rules) processing = `<responseProcessing>${scoring.rules}</responseProcessing>`;

  const modal = feedback
    .map(
      (f) =>
        `<modalFeedback outcomeIdentifier="FEEDBACK" identifier="${x(f.id)}" showHide="show">${f.xhtml}</modalFeedback>`,
    )
    .join("");
  const title = q.title ?? q.id;
  return (
    `<?xml version="1.0" encoding="UTF-8"?>\n` +
    `<assessmentItem xmlns="${QTI_NS}" xmlns:xsi="${XSI}" xsi:schemaLocation="${QTI_NS} ${QTI_XSD}" ` +
    `identifier="${x(qtiIdentifier(q.id))}" title="${x(title)}" adaptive="false" timeDependent="false">` +
    `${scoring.declaration}${outcomes}${body}${processing}${modal}</assessmentItem>\n`
  );
}

const itemPath = (q: Question) => `items/${q.id}.xml`;

export function qtiPackage(quiz: Quiz, baseUrl: string): QtiPackage {
  const items = quiz.questions.filter(exportable);
  const leftOut = quiz.questions.filter((q) => !exportable(q)).map((q) => (q.title ? `${q.id} (${q.title})` : q.id));
  const points = items.map((q) => `${q.id}: ${num(q.points)}`).join(", ");
  const description =
    `Exported from VolumeVisual. Item scores are fractions (0 to 1) of each question's points: ${points || "none"}.` +
    (leftOut.length
      ? ` Left out, because QTI 2.1 has no interaction for them (parameter tasks answered in the 3D view): ${leftOut.join(", ")}.`
      : "");
  const resources = items
    .map(
      (q) =>
        `<resource identifier="${x(`RES-${qtiIdentifier(q.id)}`)}" type="imsqti_item_xmlv2p1" href="${x(itemPath(q))}"><file href="${x(itemPath(q))}"/></resource>`,
    )
    .join("");
  const manifest =
    `<?xml version="1.0" encoding="UTF-8"?>\n` +
    `<manifest xmlns="${CP_NS}" xmlns:imsmd="${LOM_NS}" xmlns:xsi="${XSI}" ` +
    `xsi:schemaLocation="${CP_NS} ${CP_XSD} ${LOM_NS} ${LOM_XSD}" identifier="${x(`MANIFEST-${qtiIdentifier(quiz.id)}`)}">` +
    `<metadata><schema>QTIv2.1 Package</schema><schemaversion>1.0.0</schemaversion>` +
    `<imsmd:lom><imsmd:general><imsmd:title><imsmd:string>${x(quiz.title)}</imsmd:string></imsmd:title>` +
    `<imsmd:description><imsmd:string>${x(description)}</imsmd:string></imsmd:description></imsmd:general></imsmd:lom>` +
    `</metadata><organizations/><resources>${resources}</resources></manifest>\n`;
  const files: Record<string, string> = { "imsmanifest.xml": manifest };
  for (const q of items) files[itemPath(q)] = qtiItem(q, baseUrl, quiz.settings.shuffleOptions);
  return { files, leftOut };
}

/** The package as a zip (fixed timestamps, so the same quiz gives the same bytes). */
export function qtiZip(pkg: QtiPackage): Uint8Array {
  const mtime = new Date("2000-01-01T00:00:00Z");
  return zipSync(
    Object.fromEntries(Object.entries(pkg.files).map(([path, text]) => [path, [strToU8(text), { mtime }]])),
    { level: 6 },
  );
}
