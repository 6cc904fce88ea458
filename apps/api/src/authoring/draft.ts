// A course quiz's draft: the working copy an instructor edits, stored as it comes (any JSON object of the draft's
// size), with the places that keep it from being published reported as QuizSchema finds them. Saves name the
// draftUpdatedAt they edited, so a second tab cannot overwrite the first one's work unseen.
import {
  safeMigrateQuiz,
  type CourseQuizDraft,
  type DraftIssue,
  type Quiz,
  type QuizDraftContent,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import type { Prisma } from "../generated/prisma/client.ts";
import { conflict } from "../http/errors.ts";
import { quizHash } from "../quiz/load-yaml.ts";
import { courseQuizOr404, type CourseQuizRow } from "./course-quizzes.ts";
import { currentVersion } from "./versions.ts";

export type ParsedDraft = { ok: true; quiz: Quiz } | { ok: false; issues: DraftIssue[] };

/** The draft as a publishable Quiz, or every issue with its path (the editor shows each beside its field). */
export function parseDraft(draft: unknown): ParsedDraft {
  const parsed = safeMigrateQuiz(draft);
  if (parsed.success) return { ok: true, quiz: parsed.data };
  return {
    ok: false,
    issues: parsed.error.issues.map((i) => ({
      path: i.path.filter((p): p is string | number => typeof p !== "symbol"),
      message: i.message,
    })),
  };
}

/** A stored draft as an object: a course quiz always has one, but a row written by hand might not. */
export const draftObject = (draft: unknown): QuizDraftContent =>
  draft !== null && typeof draft === "object" && !Array.isArray(draft) ? (draft as QuizDraftContent) : {};

/** The draft with the fields the server owns put right: its id is the quiz's. */
export const ownedDraft = (draft: QuizDraftContent, quizId: string): QuizDraftContent => ({ ...draft, id: quizId });

/** Whether the draft, as published now, would differ from the version students get (or nothing is published). */
export function differsFromPublished(parsed: ParsedDraft, currentHash: string): boolean {
  return currentHash === "" || !parsed.ok || quizHash(parsed.quiz) !== currentHash;
}

export async function draftView(db: Db, quiz: CourseQuizRow): Promise<CourseQuizDraft> {
  const draft = draftObject(quiz.draft);
  const parsed = parseDraft(draft);
  return {
    id: quiz.id,
    title: quiz.title,
    draft,
    issues: parsed.ok ? [] : parsed.issues,
    draftUpdatedAt: (quiz.draftUpdatedAt ?? quiz.createdAt).toISOString(),
    published: await currentVersion(db, quiz),
    unpublishedChanges: differsFromPublished(parsed, quiz.currentHash),
  };
}

/** A title the draft names, when it is one the quiz row may take (the row keeps its own otherwise). */
function draftTitle(draft: QuizDraftContent): string | null {
  const t = draft["title"];
  if (typeof t !== "string") return null;
  const trimmed = t.trim();
  return trimmed.length >= 1 && trimmed.length <= 200 ? trimmed : null;
}

/**
 * Stores a new draft over the one the editor loaded (`baseUpdatedAt`); 409 when another save came in between. The
 * compare-and-set is one UPDATE, so two saves at the same moment cannot both win.
 */
export async function saveDraft(
  db: Db,
  auth: Auth,
  quizId: string,
  input: { draft: QuizDraftContent; baseUpdatedAt: string },
): Promise<CourseQuizDraft> {
  const quiz = await courseQuizOr404(db, auth, quizId, { editable: true });
  const draft = ownedDraft(input.draft, quiz.id);
  const title = draftTitle(draft);
  const base = new Date(input.baseUpdatedAt);
  const now = new Date(Math.max(Date.now(), base.getTime() + 1));
  const updated = await db.quiz.updateMany({
    where: { id: quiz.id, draftUpdatedAt: base },
    data: { draft: draft as Prisma.InputJsonObject, draftUpdatedAt: now, ...(title !== null && { title }) },
  });
  if (updated.count !== 1)
    throw conflict(
      "This quiz was changed elsewhere (another tab or another instructor) after you opened it. Reload it to see " +
        "those changes, then make yours again; copy anything you want to keep first.",
      "draft_conflict",
    );
  return draftView(db, await courseQuizOr404(db, auth, quizId));
}
