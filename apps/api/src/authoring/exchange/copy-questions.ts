// Copying questions of a quiz the instructor may read (readable.ts) to the end of a quiz of the session's course.
// A copied question whose id the draft already has is renamed ("q1" -> "q1-copy", then "q1-copy-2", ...), because
// answers and scores are keyed by question id. Texts that show another course's images get copies of those images
// in this course (course-images.ts serves an image to members of its own course only), with their links rewritten.
import { QuizDraftContentSchema, type CopyQuestions, type CourseQuizDraft } from "@volumevisual/quiz-schema";
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import type { Prisma } from "../../generated/prisma/client.ts";
import { HttpError, notFound } from "../../http/errors.ts";
import { courseQuizOr404 } from "../course-quizzes.ts";
import { draftObject, draftView } from "../draft.ts";
import type { CourseImageStorage } from "../images/image-storage.ts";
import { readableQuizContent } from "../readable.ts";
import { copyLinkedImages } from "./copy-images.ts";

const ID_MAX = 64;

/** `id`, or the first of `id-copy`, `id-copy-2`, ... that `taken` lacks (kept within the id's 64 characters). */
export function freeQuestionId(id: string, taken: ReadonlySet<string>): string {
  if (!taken.has(id)) return id;
  for (let n = 1; ; n++) {
    const suffix = n === 1 ? "-copy" : `-copy-${n}`;
    const candidate = `${id.slice(0, ID_MAX - suffix.length)}${suffix}`;
    if (!taken.has(candidate)) return candidate;
  }
}

const questionId = (q: unknown) =>
  typeof q === "object" && q !== null && typeof (q as { id?: unknown }).id === "string"
    ? (q as { id: string }).id
    : null;

export async function copyQuestions(
  db: Db,
  storage: CourseImageStorage | null,
  auth: Auth,
  quizId: string,
  input: CopyQuestions,
): Promise<CourseQuizDraft> {
  const target = await courseQuizOr404(db, auth, quizId, { editable: true });
  const source = await readableQuizContent(db, auth, input.fromQuizId);
  if (!source) throw notFound(`There is no quiz "${input.fromQuizId}" you may copy from.`);
  const sourceQuestions = Array.isArray(source.content["questions"]) ? (source.content["questions"] as unknown[]) : [];
  const wanted = [...new Set(input.questionIds)];
  const picked = wanted.map((id) => {
    const q = sourceQuestions.find((s) => questionId(s) === id);
    if (q === undefined)
      throw notFound(`The quiz "${source.title}" has no question "${id}" (it may have been removed).`);
    return structuredClone(q) as Record<string, unknown>;
  });
  const copies =
    storage && source.courseId !== null && source.courseId !== auth.courseId
      ? await copyLinkedImages(db, storage, auth, source.courseId, picked)
      : picked;

  await db.$transaction(async (tx) => {
    const [locked] = await tx.$queryRaw<{ draft: unknown; draftUpdatedAt: Date | null }[]>`
      SELECT draft, "draftUpdatedAt" FROM "Quiz" WHERE id = ${target.id} FOR UPDATE`;
    const draft = draftObject(locked?.draft);
    const existing = Array.isArray(draft["questions"]) ? (draft["questions"] as unknown[]) : [];
    const taken = new Set(existing.map(questionId).filter((id): id is string => id !== null));
    const renamed = copies.map((q) => {
      const id = freeQuestionId(String(q["id"]), taken);
      taken.add(id);
      return { ...q, id };
    });
    const next = { ...draft, questions: [...existing, ...renamed] };
    if (!QuizDraftContentSchema.safeParse(next).success)
      throw new HttpError(
        413,
        "draft_too_large",
        "With these questions the draft would be over 2 MB. Copy fewer at once.",
      );
    await tx.quiz.update({
      where: { id: target.id },
      // Later than the draft an open editor holds, so its next save over the old one is refused (draft.ts).
      data: {
        draft: next as Prisma.InputJsonObject,
        draftUpdatedAt: new Date(Math.max(Date.now(), (locked?.draftUpdatedAt?.getTime() ?? 0) + 1)),
      },
    });
  });
  return draftView(db, await courseQuizOr404(db, auth, quizId));
}
