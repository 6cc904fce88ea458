// A quiz as the shipped files of quizzes/ write it, and back. Export writes the parsed quiz (every default spelled
// out) with the keys in a fixed order and no line folding, so that exporting what an import read gives the same
// bytes again and the import of an export is the same quiz (quiz-yaml.test.ts). Import reads through the same
// parser as the shipped files (quiz/load-yaml.ts), so a problem is reported at its line in the same words.
import { type ImportIssues, type Quiz } from "@volumevisual/quiz-schema";
import { stringify } from "yaml";
import { parseQuizYaml, QuizFileError } from "../../quiz/load-yaml.ts";

/** The editors that read this comment complete and check the fields (quizzes/quiz.schema.json). */
const HEADER = "# yaml-language-server: $schema=./quiz.schema.json\n";

const QUIZ_KEYS = ["schemaVersion", "id", "title", "description", "settings", "questions"];
const QUESTION_KEYS = ["id", "title", "kind", "points", "prompt"];

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === "object" && v !== null && !Array.isArray(v);

/** The keys named first in `first`'s order, then the others in their own order. */
function ordered(value: Record<string, unknown>, first: readonly string[]): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const key of first) if (key in value) out[key] = value[key];
  for (const [key, v] of Object.entries(value)) if (!(key in out)) out[key] = v;
  return out;
}

/**
 * The file text of a quiz: a parsed Quiz, or a draft that is not valid yet (written as it is, so nothing the
 * instructor wrote is lost; its import then reports what to fix).
 */
export function quizToYaml(content: Quiz | Record<string, unknown>): string {
  const quiz = ordered(content, QUIZ_KEYS);
  if (Array.isArray(quiz["questions"]))
    quiz["questions"] = quiz["questions"].map((q: unknown) => (isObject(q) ? ordered(q, QUESTION_KEYS) : q));
  // lineWidth 0: no folding, so a long prompt is one line in the file as in the editor; literal blocks keep
  // Markdown's line breaks as they are.
  return HEADER + stringify(quiz, { lineWidth: 0, blockQuote: "literal", indentSeq: true });
}

export type ImportResult = { quiz: Quiz } | { issues: ImportIssues["issues"] };

/** Parses a quiz file as the shipped ones are parsed; every problem with its line (null where it has none). */
export function importQuizYaml(text: string, fileName: string): ImportResult {
  try {
    return { quiz: parseQuizYaml(text, fileName) };
  } catch (err) {
    if (!(err instanceof QuizFileError)) throw err;
    return { issues: err.issues.map((i) => ({ line: i.line > 0 ? i.line : null, path: i.path, message: i.message })) };
  }
}
