// What a student sees after release: the score and feedback per question, and, when the quiz reveals answers,
// the correct options and explanations, and the grader's images of parameter answers. Never called for an attempt
// that is not released.
import type { AttemptResults, Quiz } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import type { AttemptRow } from "./access.ts";
import { imagesView, parseCriteria } from "./score-views.ts";

export async function releasedResults(db: Db, attempt: AttemptRow, quiz: Quiz): Promise<AttemptResults> {
  if (!attempt.releasedAt) throw new Error("releasedResults called for an unreleased attempt");
  const scores = new Map(
    (await db.questionScore.findMany({ where: { attemptId: attempt.id } })).map((s) => [s.questionId, s]),
  );
  const reveal = quiz.settings.revealAnswersAfterRelease;
  return {
    score: attempt.score ?? 0,
    maxScore: attempt.maxScore,
    questions: quiz.questions.map((q) => {
      const s = scores.get(q.id);
      const correct = q.kind === "single-choice" ? [q.correct] : q.kind === "multiple-choice" ? q.correct : undefined;
      return {
        questionId: q.id,
        points: s?.points ?? 0,
        maxPoints: q.points,
        feedback: s?.feedback ?? "",
        criteria: parseCriteria(s?.criteria ?? []),
        images: imagesView(attempt.id, q.id, s?.images),
        ...(reveal && correct && { correctOptionIds: correct }),
        ...(reveal && q.explanation !== undefined && { explanation: q.explanation }),
      };
    }),
  };
}
