// What changed between two versions of a quiz, for people: the quiz's own fields, and per question whether it was
// added, removed, moved or changed, with each changed field's value before and after as short text. Lists of
// things with ids (options, rubric criteria, figures, variants) are matched by id, so a criterion is reported as
// itself wherever it moved; other lists and values are compared whole.
import type { Question } from "./question.ts";
import type { Quiz } from "./quiz.ts";

export interface FieldChange {
  /** Where, in the quiz file's words: "prompt", "options[b].text", "rubric.criteria[cutting].points". */
  field: string;
  /** Short text of the value; "(not set)" where it is absent. */
  before: string;
  after: string;
}

export type QuestionChangeKind = "added" | "removed" | "moved" | "changed";

export interface QuestionDiff {
  id: string;
  /** The question's title, or its id. */
  label: string;
  kind: QuestionChangeKind;
  /** Positions, from 1; null where it is not in that version. */
  before: number | null;
  after: number | null;
  /** Moved among the questions both versions have (besides any field changes). */
  moved: boolean;
  /** The changed fields; for an added or removed question its kind, points and prompt. */
  fields: FieldChange[];
}

export interface QuizDiff {
  quiz: FieldChange[];
  /** In the newer version's order, removed questions where they stood. */
  questions: QuestionDiff[];
  /** Questions the same in both, in place. */
  unchanged: number;
}

const MAX_TEXT = 140;
const NOT_SET = "(not set)";

/** A value as a person reads it in a table cell. */
export function shortText(value: unknown): string {
  if (value === undefined) return NOT_SET;
  if (value === null) return "none";
  const text = typeof value === "string" ? value : JSON.stringify(value);
  const flat = text.replace(/\s+/g, " ").trim();
  return flat.length > MAX_TEXT ? `${flat.slice(0, MAX_TEXT - 1)}…` : flat;
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === "object" && v !== null && !Array.isArray(v);
const hasIds = (v: unknown): v is { id: string }[] =>
  Array.isArray(v) && v.length > 0 && v.every((e) => isObject(e) && typeof e["id"] === "string");

function same(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((v, i) => same(v, b[i]));
  if (isObject(a) && isObject(b)) {
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    for (const k of keys) if (!same(a[k], b[k])) return false;
    return true;
  }
  return false;
}

/** Every leaf that differs between a and b, with its path. */
function fieldChanges(a: unknown, b: unknown, path: string, out: FieldChange[]): FieldChange[] {
  if (same(a, b)) return out;
  if (isObject(a) && isObject(b)) {
    const keys = [...new Set([...Object.keys(a), ...Object.keys(b)])];
    for (const k of keys) fieldChanges(a[k], b[k], path ? `${path}.${k}` : k, out);
    return out;
  }
  const byId = (v: unknown[]) => hasIds(v) || v.length === 0;
  if (Array.isArray(a) && Array.isArray(b) && (hasIds(a) || hasIds(b)) && byId(a) && byId(b)) {
    const before = new Map((a as { id: string }[]).map((e) => [e.id, e]));
    const after = new Map((b as { id: string }[]).map((e) => [e.id, e]));
    for (const [id, e] of after) fieldChanges(before.get(id), e, `${path}[${id}]`, out);
    for (const [id, e] of before) if (!after.has(id)) fieldChanges(e, undefined, `${path}[${id}]`, out);
    const common = (list: { id: string }[], other: Map<string, unknown>) =>
      list.filter((e) => other.has(e.id)).map((e) => e.id);
    const orderBefore = common(a as { id: string }[], after);
    const orderAfter = common(b as { id: string }[], before);
    if (!same(orderBefore, orderAfter))
      out.push({ field: `${path} order`, before: orderBefore.join(", "), after: orderAfter.join(", ") });
    return out;
  }
  out.push({ field: path, before: shortText(a), after: shortText(b) });
  return out;
}

/** The ids of the longest run of common questions that kept their order; the others moved. */
function inPlace(before: string[], after: string[]): Set<string> {
  const n = before.length;
  const m = after.length;
  const table = Array.from({ length: n + 1 }, () => new Array<number>(m + 1).fill(0));
  for (let i = n - 1; i >= 0; i--)
    for (let j = m - 1; j >= 0; j--)
      table[i]![j] =
        before[i] === after[j] ? table[i + 1]![j + 1]! + 1 : Math.max(table[i + 1]![j]!, table[i]![j + 1]!);
  const kept = new Set<string>();
  for (let i = 0, j = 0; i < n && j < m;) {
    if (before[i] === after[j]) {
      kept.add(before[i]!);
      i++;
      j++;
    } else if (table[i + 1]![j]! >= table[i]![j + 1]!) i++;
    else j++;
  }
  return kept;
}

const labelOf = (q: Question) => q.title ?? q.id;

/** What an added or removed question was, in a few fields: its kind, points and prompt. */
function summary(q: Question, side: "before" | "after"): FieldChange[] {
  return (["kind", "points", "prompt"] as const).map((field) => {
    const value = shortText(q[field]);
    return { field, before: side === "before" ? value : NOT_SET, after: side === "after" ? value : NOT_SET };
  });
}

export function diffQuizzes(a: Quiz, b: Quiz): QuizDiff {
  const own = (q: Quiz) => ({ title: q.title, description: q.description, settings: q.settings });
  const quiz = fieldChanges(own(a), own(b), "", []);
  const beforeIds = a.questions.map((q) => q.id);
  const afterIds = b.questions.map((q) => q.id);
  const beforeById = new Map(a.questions.map((q, i) => [q.id, { q, at: i + 1 }]));
  const afterById = new Map(b.questions.map((q, i) => [q.id, { q, at: i + 1 }]));
  const common = (ids: string[], other: Map<string, unknown>) => ids.filter((id) => other.has(id));
  const kept = inPlace(common(beforeIds, afterById), common(afterIds, beforeById));

  const questions: QuestionDiff[] = [];
  let unchanged = 0;
  const removedAt = (position: number) =>
    a.questions
      .map((q, i) => ({ q, at: i + 1 }))
      .filter(({ q, at }) => at === position && !afterById.has(q.id))
      .map(({ q, at }): QuestionDiff => ({
        id: q.id,
        label: labelOf(q),
        kind: "removed",
        before: at,
        after: null,
        moved: false,
        fields: summary(q, "before"),
      }));
  // Removed questions are listed where they stood: after the newer question that followed their predecessor.
  let cursor = 1;
  const flushRemovedUpTo = (position: number) => {
    for (; cursor <= position; cursor++) questions.push(...removedAt(cursor));
  };
  for (const [i, q] of b.questions.entries()) {
    const old = beforeById.get(q.id);
    if (!old) {
      questions.push({
        id: q.id,
        label: labelOf(q),
        kind: "added",
        before: null,
        after: i + 1,
        moved: false,
        fields: summary(q, "after"),
      });
      continue;
    }
    if (kept.has(q.id)) flushRemovedUpTo(old.at - 1);
    const fields = fieldChanges(old.q, q, "", []);
    const moved = !kept.has(q.id);
    if (fields.length === 0 && !moved) {
      unchanged++;
      continue;
    }
    questions.push({
      id: q.id,
      label: labelOf(q),
      kind: fields.length > 0 ? "changed" : "moved",
      before: old.at,
      after: i + 1,
      moved,
      fields,
    });
  }
  flushRemovedUpTo(a.questions.length);
  return { quiz, questions, unchanged };
}
