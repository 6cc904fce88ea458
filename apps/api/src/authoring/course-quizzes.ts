// A course's own quizzes: created empty or as a copy, listed beside the shipped ones, renamed, deleted (archived
// instead where placements or attempts use it, so those keep working). Every route reaches a quiz through
// `courseQuizOr404`, which only finds quizzes of the session's course: a quiz of another course is a 404.
import { randomBytes } from "node:crypto";
import {
  QUIZ_SCHEMA_VERSION,
  type CourseQuizList,
  type NewCourseQuiz,
  type QuizDraftContent,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import type { Prisma } from "../generated/prisma/client.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";
import { conflict, notFound } from "../http/errors.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { differsFromPublished, draftObject, ownedDraft, parseDraft } from "./draft.ts";
import { readableQuizContent } from "./readable.ts";
import { currentVersions } from "./versions.ts";

export const courseQuizColumns = {
  id: true,
  title: true,
  courseId: true,
  draft: true,
  draftUpdatedAt: true,
  currentHash: true,
  archivedAt: true,
  createdAt: true,
} as const;

export interface CourseQuizRow {
  id: string;
  title: string;
  courseId: string | null;
  draft: unknown;
  draftUpdatedAt: Date | null;
  currentHash: string;
  archivedAt: Date | null;
  createdAt: Date;
}

/**
 * The session course's quiz, or 404. `editable` also refuses (409) a quiz an instructor deleted while placements
 * still use it: it is kept for them, not for more editing.
 */
export async function courseQuizOr404(
  db: Db,
  auth: Pick<Auth, "courseId">,
  quizId: string,
  options: { editable?: boolean } = {},
): Promise<CourseQuizRow> {
  const row = await db.quiz.findFirst({ where: { id: quizId, courseId: auth.courseId }, select: courseQuizColumns });
  if (!row) throw notFound("This course has no such quiz (it may have been deleted).");
  if (options.editable && row.archivedAt)
    throw conflict(
      "This quiz was deleted; it is kept only for the LMS links that still open it. Duplicate it to edit a copy.",
      "quiz_archived",
    );
  return row;
}

/** "c-" and 10 base-36 characters: a valid quiz id, never a shipped file's name by convention, ~52 bits. */
export function newCourseQuizId(): string {
  const alphabet = "0123456789abcdefghijklmnopqrstuvwxyz";
  const bytes = randomBytes(10);
  return `c-${[...bytes].map((b) => alphabet[b % 36]).join("")}`;
}

/** An empty quiz that is already valid: one single-choice question to start from. */
export function starterQuiz(id: string, title: string): Prisma.InputJsonObject {
  return {
    schemaVersion: QUIZ_SCHEMA_VERSION,
    id,
    title,
    description: "",
    settings: {},
    questions: [
      {
        id: "q1",
        kind: "single-choice",
        prompt: "Write your question here.",
        points: 1,
        options: [
          { id: "a", text: "The correct answer" },
          { id: "b", text: "A wrong answer" },
        ],
        correct: "a",
      },
    ],
  };
}

export async function listCourseQuizzes(db: Db, auth: Pick<Auth, "courseId">): Promise<CourseQuizList> {
  const rows = await db.quiz.findMany({
    where: { courseId: auth.courseId, archivedAt: null },
    orderBy: [{ title: "asc" }, { id: "asc" }],
    select: { ...courseQuizColumns, _count: { select: { placements: true } } },
  });
  const published = await currentVersions(db, rows);
  const quizzes = rows.map((r) => {
    const draft = draftObject(r.draft);
    const parsed = parseDraft(draft);
    const questions = draft["questions"];
    return {
      id: r.id,
      title: r.title,
      questionCount: Array.isArray(questions) ? questions.length : 0,
      published: published.get(r.id) ?? null,
      unpublishedChanges: differsFromPublished(parsed, r.currentHash),
      issueCount: parsed.ok ? 0 : parsed.issues.length,
      placements: r._count.placements,
      draftUpdatedAt: (r.draftUpdatedAt ?? r.createdAt).toISOString(),
    };
  });
  const shippedRows = await db.quiz.findMany({
    where: { courseId: null, archivedAt: null, currentHash: { not: "" } },
    orderBy: [{ title: "asc" }, { id: "asc" }],
    select: { id: true },
  });
  const shipped = [];
  for (const r of shippedRows) {
    const v = await quizVersion(db, await currentQuizVersionId(db, r.id));
    shipped.push({ id: r.id, title: v.quiz.title, questionCount: v.quiz.questions.length, maxScore: v.maxScore });
  }
  return { quizzes, shipped };
}

/** A new quiz of the course: the starter quiz, or a copy of one the instructor may read (readable.ts). */
export async function createCourseQuiz(db: Db, auth: Auth, input: NewCourseQuiz): Promise<{ id: string }> {
  let content: QuizDraftContent | null = null;
  if (input.copyOf !== undefined) {
    const source = await readableQuizContent(db, auth, input.copyOf);
    if (!source) throw notFound(`There is no quiz "${input.copyOf}" you may copy.`);
    content = structuredClone(source.content);
  }
  return retryOnUniqueViolation(async () => {
    const id = newCourseQuizId();
    const draft = content ? { ...ownedDraft(content, id), title: input.title } : starterQuiz(id, input.title);
    await db.quiz.create({
      data: {
        id,
        title: input.title,
        courseId: auth.courseId,
        draft,
        draftUpdatedAt: new Date(),
        createdById: auth.userId,
      },
    });
    return { id };
  });
}

/**
 * The quiz's title, on the row and in the draft. It moves draftUpdatedAt on, so an editor open elsewhere learns of
 * the new title at its next save (a 409) instead of writing the old one back.
 */
export async function renameCourseQuiz(db: Db, auth: Auth, quizId: string, title: string): Promise<void> {
  const quiz = await courseQuizOr404(db, auth, quizId, { editable: true });
  await db.$transaction(async (tx) => {
    const [locked] = await tx.$queryRaw<{ draft: unknown }[]>`
      SELECT draft FROM "Quiz" WHERE id = ${quiz.id} FOR UPDATE`;
    const draft = { ...draftObject(locked?.draft), title } as Prisma.InputJsonObject;
    await tx.quiz.update({ where: { id: quiz.id }, data: { title, draft, draftUpdatedAt: new Date() } });
  });
}

/**
 * Deletes a quiz nothing uses yet; one with placements (LMS links) or attempts is archived instead: it leaves the
 * lists and takes no new placements, and its links keep opening the version they have.
 */
export async function deleteCourseQuiz(db: Db, auth: Auth, quizId: string): Promise<{ archived: boolean }> {
  const quiz = await courseQuizOr404(db, auth, quizId);
  const used = await db.resourceLink.count({ where: { quizId: quiz.id } });
  if (used > 0) {
    await db.quiz.update({ where: { id: quiz.id }, data: { archivedAt: quiz.archivedAt ?? new Date() } });
    return { archived: true };
  }
  try {
    await db.quiz.delete({ where: { id: quiz.id } });
  } catch (err) {
    // A link set up in the moment between the count and the delete: the foreign key refuses, so archive after all.
    if ((err as { code?: string }).code !== "P2003") throw err;
    await db.quiz.update({ where: { id: quiz.id }, data: { archivedAt: new Date() } });
    return { archived: true };
  }
  return { archived: false };
}
