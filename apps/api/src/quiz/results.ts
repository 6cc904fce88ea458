// What a student sees after release: the score and feedback per question, the grader's images of parameter answers,
// and, once the placement reveals the answer key to this student (quiz/reveal.ts), the correct options,
// explanations and the author's feedback on each option the student chose. Before the attempt's release, the questions released on their own and nothing else.
import type { AnswerValue, AttemptResults, Question, Quiz } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import type { AttemptRow } from "./access.ts";
import { storedAnswerValue } from "./answers-read.ts";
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

/** The options the attempt's answers chose, per choice question. */
async function chosenOptions(db: Db, attemptId: string): Promise<Map<string, string[]>> {
  const rows = await db.answer.findMany({ where: { attemptId } });
  const chosen = new Map<string, string[]>();
  for (const row of rows) {
    let value: AnswerValue;
    try {
      value = storedAnswerValue(row);
    } catch {
      continue;
    }
    if (value.kind === "single-choice" && value.optionId !== null) chosen.set(row.questionId, [value.optionId]);
    if (value.kind === "multiple-choice") chosen.set(row.questionId, value.optionIds);
  }
  return chosen;
}

/** The author's feedback on each chosen option that has some, in the options' order. */
function feedbackOfChosen(q: Question, chosen: readonly string[]): { optionId: string; feedback: string }[] {
  if (q.kind !== "single-choice" && q.kind !== "multiple-choice") return [];
  return q.options
    .filter((o) => chosen.includes(o.id) && o.feedback !== undefined && o.feedback.trim() !== "")
    .map((o) => ({ optionId: o.id, feedback: o.feedback! }));
}

/**
 * What the student sees of an attempt's scores: everything once the attempt is released; before that, only the
 * questions released on their own (dashboard/release.ts), with `score` and `maxScore` summed over those alone; null
 * while nothing is released. A question not released sends nothing of its own, not even its feedback, and the key
 * is revealed only for released questions.
 */
export async function releasedResults(
  db: Db,
  attempt: AttemptRow,
  quiz: Quiz,
  /** Asked only when something is released: whether the student may see the key now. */
  revealed: () => Promise<boolean>,
): Promise<AttemptResults | null> {
  const scores = new Map(
    (await db.questionScore.findMany({ where: { attemptId: attempt.id } })).map((s) => [s.questionId, s]),
  );
  const whole = attempt.releasedAt !== null;
  const shown = whole ? quiz.questions : quiz.questions.filter((q) => scores.get(q.id)?.releasedAt);
  if (shown.length === 0) return null;
  const reveal = await revealed();
  const chosen = reveal ? await chosenOptions(db, attempt.id) : new Map<string, string[]>();
  const questions = shown.map((q) => {
    const optionFeedback = reveal ? feedbackOfChosen(q, chosen.get(q.id) ?? []) : [];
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
      ...(optionFeedback.length > 0 && { optionFeedback }),
    };
  });
  const sum = (f: (r: (typeof questions)[number]) => number) => questions.reduce((n, r) => n + f(r), 0);
  return {
    score: whole ? (attempt.score ?? 0) : Math.round(sum((r) => r.points) * 1000) / 1000,
    maxScore: whole ? attempt.maxScore : sum((r) => r.maxPoints),
    questions,
  };
}
