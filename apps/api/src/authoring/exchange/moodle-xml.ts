// A quiz's choice and text questions as Moodle XML (the format of Moodle's question import, "Moodle XML format"):
// multichoice and essay questions in a category named for the quiz. Texts go as html (Markdown rendered by
// markdown-xhtml.ts, math as \(...\) for Moodle's MathJax filter), since Moodle's own markdown format knows no math.
//
// A multichoice question's grade is the sum of the chosen answers' fractions, kept within 0-100 %. Our rules
// (quiz-schema question.ts, PartialCreditSchema):
// - single choice: 100 for the correct answer, 0 for the others (exact);
// - `right-minus-wrong`: +100/C per correct answer, -100/(N-C) per incorrect one (exact);
// - `all-or-nothing`: Moodle's multichoice cannot say it (core Moodle has no all-or-nothing rule); exported as
//   +100/C per correct answer and -100 per incorrect one: a wrong pick still zeroes the score, but a partly right
//   answer earns R/C instead of 0;
// - `per-option`: cannot be said either (its unchosen incorrect options earn credit); exported as right-minus-wrong.
// Moodle's import takes each fraction to the nearest grade of its fixed list (100, 90, 83.33333, 80, 75, 70,
// 66.66667, 60, 50, 40, 33.33333, 30, 25, 20, 16.66667, 14.28571, 12.5, 11.11111, 10, 5, 0 and their negatives):
// 100/C is on it for C from 1 to 10, so beyond 10 correct (or incorrect) options Moodle rounds. Where the rule is
// not exact, an XML comment in the question says so.
// Parameter tasks have no Moodle question type and are left out (named in a comment at the top).
import type {
  MultipleChoiceQuestion,
  Question,
  Quiz,
  SingleChoiceQuestion,
  TextQuestion,
} from "@volumevisual/quiz-schema";
import { markdownToXhtml } from "./markdown-xhtml.ts";
import { cdata, xmlComment, xmlEscape as x } from "./xml-text.ts";

type Choice = SingleChoiceQuestion | MultipleChoiceQuestion;

const fraction = (n: number) => String(Math.round(n * 1e5) / 1e5);
const html = (tag: string, markdown: string, baseUrl: string) =>
  `<${tag} format="html"><text>${cdata(markdownToXhtml(markdown, baseUrl))}</text></${tag}>`;

/** Each option's fraction in percent, and a note where Moodle cannot express the rule exactly. */
export function moodleFractions(q: Choice): { fractions: number[]; note: string | null } {
  if (q.kind === "single-choice")
    return { fractions: q.options.map((o) => (o.id === q.correct ? 100 : 0)), note: null };
  const correct = new Set(q.correct);
  const c = correct.size;
  const wrong = q.options.length - c;
  const plus = 100 / c;
  if (q.partialCredit === "all-or-nothing")
    return {
      fractions: q.options.map((o) => (correct.has(o.id) ? plus : -100)),
      note: 'partial credit "all-or-nothing" has no Moodle equivalent: a partly right answer earns R/C here',
    };
  const fractions = q.options.map((o) => (correct.has(o.id) ? plus : wrong === 0 ? 0 : -100 / wrong));
  return {
    fractions,
    note:
      q.partialCredit === "per-option"
        ? 'partial credit "per-option" has no Moodle equivalent: exported as right-minus-wrong'
        : null,
  };
}

function common(q: Question, baseUrl: string): string {
  return (
    `<name><text>${x(q.title ?? q.id)}</text></name>` +
    html("questiontext", q.prompt, baseUrl) +
    html("generalfeedback", q.explanation ?? "", baseUrl) +
    `<defaultgrade>${fraction(q.points)}</defaultgrade><penalty>0</penalty><hidden>0</hidden>` +
    `<idnumber>${x(q.id)}</idnumber>`
  );
}

function choiceQuestion(q: Choice, baseUrl: string, shuffleDefault: boolean): string {
  const { fractions, note } = moodleFractions(q);
  const answers = q.options
    .map(
      (o, i) =>
        `<answer fraction="${fraction(fractions[i] ?? 0)}" format="html"><text>${cdata(markdownToXhtml(o.text, baseUrl))}</text>` +
        `${html("feedback", o.feedback ?? "", baseUrl)}</answer>`,
    )
    .join("");
  return (
    `<question type="multichoice">${note ? xmlComment(note) : ""}${common(q, baseUrl)}` +
    `<single>${q.kind === "single-choice"}</single><shuffleanswers>${q.shuffleOptions ?? shuffleDefault}</shuffleanswers>` +
    `<answernumbering>abc</answernumbering><showstandardinstruction>0</showstandardinstruction>` +
    `${answers}</question>`
  );
}

function essayQuestion(q: TextQuestion, baseUrl: string): string {
  const items = (q.rubricItems ?? []).map((r) => `- ${fraction(r.points)} points: ${r.description}`).join("\n");
  const graderInfo = [q.graderNotes ?? "", items].filter(Boolean).join("\n\n");
  return (
    `<question type="essay">${common(q, baseUrl)}<responseformat>editor</responseformat><responserequired>1</responserequired>` +
    `<responsefieldlines>15</responsefieldlines><attachments>0</attachments><attachmentsrequired>0</attachmentsrequired>` +
    `${html("graderinfo", graderInfo, baseUrl)}<responsetemplate format="html"><text></text></responsetemplate></question>`
  );
}

export interface MoodleExport {
  xml: string;
  leftOut: string[];
}

export function moodleXml(quiz: Quiz, baseUrl: string): MoodleExport {
  const leftOut = quiz.questions
    .filter((q) => q.kind === "parameter-task")
    .map((q) => (q.title ? `${q.id} (${q.title})` : q.id));
  const questions = quiz.questions
    .map((q) =>
      q.kind === "parameter-task"
        ? ""
        : q.kind === "text"
          ? essayQuestion(q, baseUrl)
          : choiceQuestion(q, baseUrl, quiz.settings.shuffleOptions),
    )
    .join("\n");
  const comment = leftOut.length
    ? `${xmlComment(`Left out: parameter tasks have no Moodle question type: ${leftOut.join(", ")}`)}\n`
    : "";
  const category = `<question type="category"><category><text>${x(`$course$/VolumeVisual/${quiz.title.replace(/\//g, "//")}`)}</text></category></question>`;
  return {
    xml: `<?xml version="1.0" encoding="UTF-8"?>\n${comment}<quiz>\n${category}\n${questions}\n</quiz>\n`,
    leftOut,
  };
}
