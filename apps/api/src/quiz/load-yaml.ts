// Quiz files as authors write them: YAML (or JSON, which is YAML), validated by the quiz schema. Every problem
// is reported as `file:line:column: path: message`, pointing at the value that is wrong (or at the mapping that
// lacks a required key), so an author can fix a 1,000-line file without guessing.
import { createHash } from "node:crypto";
import { readdirSync, readFileSync } from "node:fs";
import { isAbsolute, join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { safeMigrateQuiz, type Quiz } from "@volumevisual/quiz-schema";
import { isMap, isPair, isScalar, isSeq, LineCounter, parseDocument, type Document } from "yaml";

export interface QuizFileIssue {
  file: string;
  line: number;
  column: number;
  /** Where in the quiz, e.g. `questions[5].rubric.criteria[0].points`; empty for syntax errors. */
  path: string;
  message: string;
}

export class QuizFileError extends Error {
  override name = "QuizFileError";
  constructor(readonly issues: QuizFileIssue[]) {
    super(issues.map(formatIssue).join("\n"));
  }
}

export function formatIssue(i: QuizFileIssue): string {
  return `${i.file}:${i.line}:${i.column}: ${i.path ? `${i.path}: ` : ""}${i.message}`;
}

function formatPath(path: readonly PropertyKey[]): string {
  return path.reduce<string>(
    (acc, part) => (typeof part === "number" ? `${acc}[${part}]` : acc ? `${acc}.${String(part)}` : String(part)),
    "",
  );
}

/** The node a zod issue path points at, or the deepest existing ancestor (a missing key points at its mapping). */
function locate(doc: Document, path: readonly PropertyKey[], atKey = false): number {
  let node: unknown = doc.contents;
  let offset = (doc.contents as { range?: [number, number, number] } | null)?.range?.[0] ?? 0;
  for (const [i, part] of path.entries()) {
    let next: unknown;
    if (isMap(node)) {
      const pair = node.items.find((p) => isPair(p) && isScalar(p.key) && String(p.key.value) === String(part));
      next = atKey && i === path.length - 1 ? pair?.key : (pair?.value ?? pair?.key);
    } else if (isSeq(node) && typeof part === "number") {
      next = node.items[part];
    }
    const range = (next as { range?: [number, number, number] } | undefined)?.range;
    if (!range) break;
    node = next;
    offset = range[0];
  }
  return offset;
}

/** Parses and validates one quiz file; throws QuizFileError listing every problem found. */
export function parseQuizYaml(text: string, file: string): Quiz {
  return parseYamlFile(text, file, safeMigrateQuiz);
}

type Validated<T> =
  | { success: true; data: T }
  | { success: false; error: { issues: readonly { path: readonly PropertyKey[]; message: string }[] } };

/**
 * Parses one YAML file and validates it with `validate` (a zod safeParse), reporting syntax errors, schema issues
 * and keys the schema does not name at their line and column. Quizzes and surveys (survey/load-surveys.ts) share it.
 */
export function parseYamlFile<T>(text: string, file: string, validate: (raw: unknown) => Validated<T>): T {
  const lines = new LineCounter();
  const doc = parseDocument(text, { lineCounter: lines, prettyErrors: false, uniqueKeys: true, merge: true });
  const at = (offset: number) => lines.linePos(offset);
  if (doc.errors.length > 0) {
    throw new QuizFileError(
      doc.errors.map((e) => {
        const { line, col } = at(e.pos[0]);
        return { file, line, column: col, path: "", message: e.message.split("\n")[0] ?? e.message };
      }),
    );
  }
  let raw: unknown;
  try {
    raw = doc.toJS({ maxAliasCount: 10_000 });
  } catch (err) {
    throw new QuizFileError([{ file, line: 1, column: 1, path: "", message: String(err) }]);
  }
  const result = validate(raw);
  if (result.success) {
    // zod drops keys its schemas do not name; for an author that is a typo or a misplaced field, so say so.
    const unknown = droppedKeys(raw, result.data, []);
    if (unknown.length === 0) return result.data;
    throw new QuizFileError(
      unknown.map((path) => {
        const { line, col } = at(locate(doc, path, true));
        return { file, line, column: col, path: formatPath(path), message: `unknown key "${String(path.at(-1))}"` };
      }),
    );
  }
  throw new QuizFileError(
    result.error.issues.map((issue) => {
      const { line, col } = at(locate(doc, issue.path));
      return { file, line, column: col, path: formatPath(issue.path), message: issue.message };
    }),
  );
}

/** Paths of keys present in the input but absent from the parsed output (arrays are compared index by index). */
function droppedKeys(raw: unknown, parsed: unknown, path: (string | number)[]): (string | number)[][] {
  if (Array.isArray(raw) && Array.isArray(parsed))
    return raw.flatMap((item, i) => droppedKeys(item, parsed[i], [...path, i]));
  if (isObject(raw) && isObject(parsed))
    return Object.keys(raw).flatMap((key) =>
      key in parsed
        ? droppedKeys(raw[key], parsed[key], [...path, key])
        : raw[key] === undefined
          ? []
          : [[...path, key]],
    );
  return [];
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === "object" && v !== null && !Array.isArray(v);

/** JSON with object keys sorted, so that equal quizzes hash equally whatever the key order or comments. */
export function canonicalJson(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(canonicalJson).join(",")}]`;
  if (value && typeof value === "object") {
    const entries = Object.entries(value)
      .filter(([, v]) => v !== undefined)
      .sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));
    return `{${entries.map(([k, v]) => `${JSON.stringify(k)}:${canonicalJson(v)}`).join(",")}}`;
  }
  return JSON.stringify(value);
}

export const quizHash = (quiz: Quiz) => createHash("sha256").update(canonicalJson(quiz)).digest("hex");

const repoRoot = fileURLToPath(new URL("../../../../", import.meta.url));

/** How a quiz file is named in messages and in the database: relative to the repository, or absolute outside it. */
export function quizFileName(path: string): string {
  const rel = relative(repoRoot, path);
  return rel.startsWith("..") || isAbsolute(rel) ? path : rel;
}

export interface LoadedQuiz {
  quiz: Quiz;
  /** As quizFileName names it, e.g. "quizzes/volumevisual-paper.yaml". */
  file: string;
  hash: string;
}

/** Every `*.yaml`/`*.yml`/`*.json` quiz in a directory (not recursive); invalid files are reported, not thrown. */
export function loadQuizDirectory(dir: string): { quizzes: LoadedQuiz[]; errors: QuizFileError[] } {
  const quizzes: LoadedQuiz[] = [];
  const errors: QuizFileError[] = [];
  let names: string[];
  try {
    names = readdirSync(dir).filter((n) => /\.(ya?ml|json)$/.test(n) && !n.endsWith(".schema.json"));
  } catch {
    return { quizzes, errors };
  }
  const byId = new Map<string, string>();
  for (const name of names.sort()) {
    const path = join(dir, name);
    const file = quizFileName(path);
    try {
      const quiz = parseQuizYaml(readFileSync(path, "utf8"), file);
      const other = byId.get(quiz.id);
      if (other) {
        errors.push(
          new QuizFileError([
            { file, line: 1, column: 1, path: "id", message: `"${quiz.id}" is also the id of ${other}` },
          ]),
        );
        continue;
      }
      byId.set(quiz.id, file);
      quizzes.push({ quiz, file, hash: quizHash(quiz) });
    } catch (err) {
      errors.push(
        err instanceof QuizFileError
          ? err
          : new QuizFileError([{ file, line: 1, column: 1, path: "", message: String(err) }]),
      );
    }
  }
  return { quizzes, errors };
}
