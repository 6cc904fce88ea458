// A person's score on the grading page before it is saved: points and a comment per criterion (a parameter task)
// or a total, a free adjustment and feedback. The total shown is what the server will store: the criteria (or the
// total) plus the adjustment, clamped to 0..max (apps/api quiz/grading.ts scoreQuestionIn).
import type { CriterionResult, ScoreInput } from "@volumevisual/quiz-schema";

export interface CriterionDraft {
  id: string;
  label: string;
  maxPoints: number;
  points: number;
  comment: string;
  /** Points differ from the grader's (or a comment was added): this is a person's judgement. */
  changed: boolean;
}

export interface ScoreDraft {
  criteria: CriterionDraft[];
  /** For questions without criteria. */
  total: number;
  adjustment: number;
  feedback: string;
}

export function draftFrom(
  rubric: readonly { id: string; label: string; points: number }[],
  saved: readonly CriterionResult[],
  total: number | null,
  adjustment: number,
  feedback: string,
): ScoreDraft {
  const byId = new Map(saved.map((c) => [c.id, c]));
  return {
    criteria: rubric.map((r) => {
      const s = byId.get(r.id);
      return {
        id: r.id,
        label: r.label,
        maxPoints: r.points,
        points: s && !s.pending ? s.points : 0,
        comment: "",
        changed: false,
      };
    }),
    // The stored total includes the adjustment; the draft's total is before it.
    total: total === null ? 0 : total - adjustment,
    adjustment,
    feedback,
  };
}

/** Digit key: full points <-> none. */
export function toggleCriterion(d: ScoreDraft, index: number): ScoreDraft {
  const c = d.criteria[index];
  if (!c) return d;
  const points = c.points === c.maxPoints ? 0 : c.maxPoints;
  return { ...d, criteria: d.criteria.map((x, i) => (i === index ? { ...x, points, changed: true } : x)) };
}

export function setCriterion(d: ScoreDraft, index: number, patch: Partial<Pick<CriterionDraft, "points" | "comment">>) {
  return { ...d, criteria: d.criteria.map((x, i) => (i === index ? { ...x, ...patch, changed: true } : x)) };
}

const round = (x: number) => Math.round(x * 1000) / 1000;

/** The total the server will store. */
export function draftTotal(d: ScoreDraft, max: number): { raw: number; clamped: number } {
  const sum = d.criteria.length > 0 ? d.criteria.reduce((n, c) => n + c.points, 0) : d.total;
  const raw = round(sum + d.adjustment);
  return { raw, clamped: round(Math.min(max, Math.max(0, raw))) };
}

/**
 * The body of the score: a comment kept only where given (a criterion the person did not touch keeps the grader's
 * sentence out of the person's comment).
 */
export function scoreInput(d: ScoreDraft): ScoreInput {
  const common = { feedback: d.feedback, ...(d.adjustment !== 0 && { adjustment: d.adjustment }) };
  if (d.criteria.length === 0) return { points: d.total, ...common };
  return { criteria: d.criteria.map((c) => ({ id: c.id, points: c.points, comment: c.comment })), ...common };
}
