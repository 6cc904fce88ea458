// What a student sees after release: the score and feedback per question, the grader's images of parameter answers,
// and, once the placement reveals the answer key to this student (quiz/reveal.ts), the correct options and
// explanations. Never called for an attempt that is not released.
import type { AttemptResults, Quiz } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import type { AttemptRow } from "./access.ts";
import { currentQuizVersionId, quizVersion } from "./quiz-store.ts";
import { answersRevealed } from "./reveal.ts";
import { imagesView, parseCriteria } from "./score-views.ts";
import { effectiveSettings, parseOverrides } from "./settings.ts";

/** Whether the attempt's student may see the answer key now (the placement's settings, their attempts). */
export async function keyRevealedTo(db: Db, attempt: Pick<AttemptRow, "resourceLinkId" | "userId">): Promise<boolean> {
  const placement = await db.resourceLink.findUniqueOrThrow({
    where: { id: attempt.resourceLinkId },
    select: { quizId: true, settings: true },
  });
  if (!placement.quizId) return false;
  // The settings students see on the placement (quiz/attempts.ts placementSettings): the current quiz version's.
  const { quiz } = await quizVersion(db, await currentQuizVersionId(db, placement.quizId));
  const settings = effectiveSettings(quiz.settings, parseOverrides(placement.settings));
  const [attempts, accommodation] = await Promise.all([
    db.attempt.findMany({
      where: { resourceLinkId: attempt.resourceLinkId, userId: attempt.userId },
      select: { status: true },
    }),
    db.accommodation.findUnique({
      where: { resourceLinkId_userId: { resourceLinkId: attempt.resourceLinkId, userId: attempt.userId } },
      select: { extraAttempts: true },
    }),
  ]);
  return answersRevealed(settings, { attempts, extraAttempts: accommodation?.extraAttempts ?? 0 }, new Date());
}

export async function releasedResults(
  db: Db,
  attempt: AttemptRow,
  quiz: Quiz,
  reveal: boolean,
): Promise<AttemptResults> {
  if (!attempt.releasedAt) throw new Error("releasedResults called for an unreleased attempt");
  const scores = new Map(
    (await db.questionScore.findMany({ where: { attemptId: attempt.id } })).map((s) => [s.questionId, s]),
  );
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
