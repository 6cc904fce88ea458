// The score form's values (ScoreForm.tsx): filled in from the question's current score (the grader's points and
// sentences, or a person's), and turned back into the PUT /api/attempts/:id/scores/:questionId body
// (ScoreInputSchema, packages/quiz-schema/src/api/grading.ts) with a message for the first invalid field.
import type { Question, QuestionScore, ScoreInput } from "@volumevisual/quiz-schema";

export interface CriterionDraft {
  points: string;
  comment: string;
}

export interface ScoreDraft {
  total: string;
  criteria: Record<string, CriterionDraft>;
  feedback: string;
}

/**
 * A criterion the grader left for a person starts empty, points and comment, so that nobody saves its placeholder
 * 0 or the grader's "a person will judge this" as the person's verdict by accident.
 */
export function draftOf(question: Question, score: QuestionScore | undefined): ScoreDraft {
  const saved = new Map(score?.criteria.map((c) => [c.id, c]) ?? []);
  const rubric = question.kind === "parameter-task" ? question.rubric.criteria : [];
  return {
    total: score?.points === null || score?.points === undefined ? "" : String(score.points),
    criteria: Object.fromEntries(
      rubric.map((c) => {
        const s = saved.get(c.id);
        const judged = s !== undefined && !s.pending;
        return [c.id, { points: judged ? String(s.points) : "", comment: judged ? s.comment : "" }];
      }),
    ),
    feedback: score?.feedback ?? "",
  };
}

export function inputOf(question: Question, draft: ScoreDraft): { input: ScoreInput } | { error: string } {
  const rubric = question.kind === "parameter-task" ? question.rubric.criteria : [];
  const valid = (text: string, max: number) => {
    const n = Number(text);
    return text.trim() !== "" && Number.isFinite(n) && n >= 0 && n <= max ? n : null;
  };
  if (rubric.length > 0) {
    const criteria = [];
    for (const c of rubric) {
      const d = draft.criteria[c.id];
      const p = valid(d?.points ?? "", c.points);
      if (p === null) return { error: `"${c.label}": give 0 to ${c.points} points.` };
      criteria.push({ id: c.id, points: p, comment: d?.comment ?? "" });
    }
    return { input: { criteria, feedback: draft.feedback } };
  }
  const p = valid(draft.total, question.points);
  if (p === null) return { error: `Give 0 to ${question.points} points.` };
  return { input: { points: p, feedback: draft.feedback } };
}
