// The draft's issues: what QuizSchema says of it here and now (instant, as the author types), together with what
// the server said of the version it saved (the same schema, plus what only the server knows, such as the data sets
// it has). Each issue has a path into the draft, which names the field it belongs beside (fieldId) and the
// question it concerns.
import { QuizSchema, type DraftIssue } from "@volumevisual/quiz-schema";

export type Path = readonly (string | number)[];

/** The issues QuizSchema finds in a draft (none when it would publish as it is). */
export function clientIssues(draft: unknown): DraftIssue[] {
  const result = QuizSchema.safeParse(draft);
  if (result.success) return [];
  return result.error.issues.map((i) => ({
    path: i.path.filter((p): p is string | number => typeof p !== "symbol"),
    message: i.message,
  }));
}

const key = (i: DraftIssue) => `${i.path.join("\u0000")}\u0001${i.message}`;

/** Both lists without repeats: the client's first (they are current), then the server's others. */
export function mergeIssues(client: readonly DraftIssue[], server: readonly DraftIssue[]): DraftIssue[] {
  const seen = new Set(client.map(key));
  return [...client, ...server.filter((i) => !seen.has(key(i)))];
}

const startsWith = (path: Path, prefix: Path) => prefix.every((p, i) => path[i] === p);

/** The issues under `prefix`, with their paths relative to it. */
export function issuesUnder(issues: readonly DraftIssue[], prefix: Path): DraftIssue[] {
  return issues.filter((i) => startsWith(i.path, prefix)).map((i) => ({ ...i, path: i.path.slice(prefix.length) }));
}

/** The issues of exactly this field (or of what lies under it, with `deep`). */
export function issuesAt(issues: readonly DraftIssue[], path: Path, deep = false): DraftIssue[] {
  return issues.filter((i) =>
    deep ? startsWith(i.path, path) : i.path.length === path.length && startsWith(i.path, path),
  );
}

/** The element id of the field at a draft path. */
export const fieldId = (path: Path): string => `draft-field-${path.join("-")}`;

/** The id of the field an issue at `path` concerns: the deepest one on the page, else its question's. */
export function focusTarget(path: Path, exists: (id: string) => boolean): string | null {
  for (let n = path.length; n > 0; n--) {
    const id = fieldId(path.slice(0, n));
    if (exists(id)) return id;
  }
  return null;
}

/** The index of the question an issue path concerns, or null for the quiz's own fields. */
export const questionIndexOf = (path: Path): number | null =>
  path[0] === "questions" && typeof path[1] === "number" ? path[1] : null;

/** "questions › 2 › options › 0 › text" in words: "option 1, text". */
export function describePath(path: Path): string {
  const parts: string[] = [];
  for (let i = 0; i < path.length; i++) {
    const p = path[i];
    const next = path[i + 1];
    if (typeof p === "string" && typeof next === "number") {
      parts.push(`${singular(p)} ${next + 1}`);
      i++;
    } else parts.push(String(p));
  }
  return parts.join(", ");
}

const SINGULAR: Record<string, string> = {
  questions: "question",
  options: "option",
  criteria: "criterion",
  rubricItems: "rubric item",
  figures: "figure",
  variants: "variant",
  correct: "correct option",
};
const singular = (s: string) => SINGULAR[s] ?? s;
