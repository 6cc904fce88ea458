// The comment library (prisma/schema.prisma GradingComment): reusable comments of one question in one placement,
// listed most used first, so the comments a grader keeps typing are the ones at hand. Inserting one counts a use.
import type { GradingComment } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { notFound } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";

interface CommentRow {
  id: string;
  questionId: string;
  text: string;
  uses: number;
  createdAt: Date;
}

const view = (c: CommentRow): GradingComment => ({
  id: c.id,
  questionId: c.questionId,
  text: c.text,
  uses: c.uses,
  createdAt: c.createdAt.toISOString(),
});

/** Any question of the placement's quiz has a library (text answers and parameter tasks alike). */
async function assertQuestion(db: Db, placement: PlacementRow, questionId: string): Promise<void> {
  const { questions } = await quizVersion(db, await currentQuizVersionId(db, placement.quizId));
  if (!questions.has(questionId)) throw notFound(`This quiz has no question "${questionId}".`);
}

/** Most used first; among equally used, the newest first (just saved is likely wanted again soon). */
export async function listComments(db: Db, placement: PlacementRow, questionId: string): Promise<GradingComment[]> {
  await assertQuestion(db, placement, questionId);
  const rows = await db.gradingComment.findMany({
    where: { resourceLinkId: placement.id, questionId },
    orderBy: [{ uses: "desc" }, { createdAt: "desc" }, { id: "asc" }],
  });
  return rows.map(view);
}

export async function createComment(
  db: Db,
  userId: string,
  placement: PlacementRow,
  questionId: string,
  text: string,
): Promise<GradingComment> {
  await assertQuestion(db, placement, questionId);
  const row = await db.gradingComment.create({
    data: { resourceLinkId: placement.id, questionId, text, createdById: userId },
  });
  return view(row);
}

/** Counts one use (a grader inserted it) and returns the comment, in one statement. */
export async function useComment(db: Db, placement: PlacementRow, commentId: string): Promise<GradingComment> {
  const { count } = await db.gradingComment.updateMany({
    where: { id: commentId, resourceLinkId: placement.id },
    data: { uses: { increment: 1 } },
  });
  if (count === 0) throw notFound("No such comment in this placement.");
  return view(await db.gradingComment.findUniqueOrThrow({ where: { id: commentId } }));
}

export async function deleteComment(db: Db, placement: PlacementRow, commentId: string): Promise<void> {
  const { count } = await db.gradingComment.deleteMany({ where: { id: commentId, resourceLinkId: placement.id } });
  if (count === 0) throw notFound("No such comment in this placement.");
}
