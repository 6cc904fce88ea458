// The answers "Score past answers" grades: the final parameter answer to one question of every submitted attempt in
// the course's placements of the quiz, each as the attempt's own variant of the drafted question, named as staff see
// the student there (an alias where the placement grades anonymously, dashboard/aliases.ts), with the points the
// answer has now.
import { questionForAttempt, type ParameterTask, type RenderParams } from "@volumevisual/quiz-schema";
import { studentAlias } from "../../dashboard/aliases.ts";
import type { Db } from "../../db/client.ts";
import { storedAnswerValue } from "../../quiz/answers-read.ts";
import { parseOverrides } from "../../quiz/settings.ts";

export interface PastAnswer {
  label: string;
  params: RenderParams;
  question: ParameterTask;
  currentPoints: number | null;
}

export async function pastAnswers(
  db: Db,
  scope: { courseId: string; quizId: string; questionId: string },
  task: ParameterTask,
): Promise<PastAnswer[]> {
  const placements = await db.resourceLink.findMany({
    where: { courseId: scope.courseId, quizId: scope.quizId },
    select: { id: true, title: true, settings: true, gradingSalt: true },
    orderBy: { createdAt: "asc" },
  });
  if (placements.length === 0) return [];
  const attempts = await db.attempt.findMany({
    where: { resourceLinkId: { in: placements.map((p) => p.id) }, status: "submitted" },
    select: {
      id: true,
      number: true,
      seed: true,
      userId: true,
      resourceLinkId: true,
      user: { select: { displayName: true } },
    },
    orderBy: [{ submittedAt: "asc" }, { id: "asc" }],
  });
  const ids = attempts.map((a) => a.id);
  const [answers, scores] = await Promise.all([
    db.answer.findMany({ where: { attemptId: { in: ids }, questionId: scope.questionId } }),
    db.questionScore.findMany({
      where: { attemptId: { in: ids }, questionId: scope.questionId },
      select: { attemptId: true, points: true },
    }),
  ]);
  const answerOf = new Map(answers.map((a) => [a.attemptId, a]));
  const pointsOf = new Map(scores.map((s) => [s.attemptId, s.points]));
  const byId = new Map(placements.map((p) => [p.id, p]));
  const out: PastAnswer[] = [];
  for (const a of attempts) {
    const stored = answerOf.get(a.id);
    if (!stored) continue;
    let value;
    try {
      value = storedAnswerValue(stored);
    } catch {
      continue; // an answer that cannot be read is not graded now either
    }
    if (value.kind !== "parameter-task") continue;
    const p = byId.get(a.resourceLinkId)!;
    const who =
      parseOverrides(p.settings).anonymousGrading === true ? studentAlias(p.gradingSalt, a.userId) : a.user.displayName;
    const where = placements.length > 1 ? ` in ${p.title || "an untitled placement"}` : "";
    out.push({
      label: `${who}, attempt ${a.number}${where}`,
      params: value.params,
      question: questionForAttempt(task, a.seed),
      currentPoints: pointsOf.get(a.id) ?? null,
    });
  }
  return out;
}
