// The saved versions of one answer for staff: the AnswerRevision rows that the save statement appends
// (quiz/save-answer.ts), read through the one answer migration (quiz/answers-read.ts), each with what it changed
// and whether the submitted answer appeared all at once (revision-diff.ts).
import type { AnswerRevision, AnswerRevisionList } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { notFound } from "../http/errors.ts";
import { attemptFor } from "../quiz/access.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { allAtOnce, answerChanges } from "./revision-diff.ts";

export async function answerRevisions(
  db: Db,
  auth: Auth,
  attemptId: string,
  questionId: string,
): Promise<AnswerRevisionList> {
  const attempt = await attemptFor(db, auth, attemptId);
  const { questions } = await quizVersion(db, attempt.quizVersionId);
  const question = questions.get(questionId);
  if (!question) throw notFound(`This quiz has no question "${questionId}".`);
  const rows = await db.answerRevision.findMany({
    where: { attemptId: attempt.id, questionId },
    orderBy: { version: "asc" },
  });
  const initial = question.kind === "parameter-task" ? question.scene.initial : null;
  const revisions: AnswerRevision[] = [];
  let previous: AnswerRevision["value"] | null = null;
  for (const row of rows) {
    const value = storedAnswerValue({ ...row, questionId });
    revisions.push({
      version: row.version,
      savedAt: row.savedAt.toISOString(),
      value,
      changes: answerChanges(previous, value, initial),
    });
    previous = value;
  }
  return { attemptId: attempt.id, questionId, revisions, allAtOnce: allAtOnce(revisions) };
}
