// Which quizzes an instructor may read to copy from (duplicating a whole quiz, the question bank): a shipped quiz
// (its current version), one of the session's course (its draft), or a course quiz of another course where the
// same user is an instructor (its draft). Every copy path asks here, so the rule lives in one place.
import type { Db } from "../db/client.ts";
import type { Auth } from "../auth/session.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";

export interface ReadableQuiz {
  id: string;
  title: string;
  /** The owning course; null for a shipped quiz. */
  courseId: string | null;
  /**
   * A shipped quiz's current version (a parsed Quiz), or a course quiz's draft (a QuizInput that may not be valid
   * yet). A copy of it is the caller's to make: this object may be shared with a cache.
   */
  content: Record<string, unknown>;
}

/** The quiz's content if `auth`'s user may read it, else null (the caller answers 404: no hint that it exists). */
export async function readableQuizContent(
  db: Db,
  auth: Pick<Auth, "userId" | "courseId">,
  quizId: string,
): Promise<ReadableQuiz | null> {
  const row = await db.quiz.findUnique({
    where: { id: quizId },
    select: { id: true, title: true, courseId: true, draft: true, currentHash: true },
  });
  if (!row) return null;
  if (row.courseId === null) {
    if (row.currentHash === "") return null;
    const { quiz } = await quizVersion(db, await currentQuizVersionId(db, row.id));
    return { id: row.id, title: quiz.title, courseId: null, content: quiz as unknown as Record<string, unknown> };
  }
  if (row.courseId !== auth.courseId) {
    const enrollment = await db.enrollment.findUnique({
      where: { userId_courseId: { userId: auth.userId, courseId: row.courseId } },
      select: { role: true },
    });
    if (enrollment?.role !== "instructor") return null;
  }
  const draft = row.draft;
  if (draft === null || typeof draft !== "object" || Array.isArray(draft)) return null;
  return { id: row.id, title: row.title, courseId: row.courseId, content: draft };
}
