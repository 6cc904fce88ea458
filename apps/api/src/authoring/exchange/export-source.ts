// What an export writes: a quiz the instructor may read (readable.ts), as its draft (the default) or as one of its
// published versions. QTI and Moodle XML need a valid quiz; YAML also writes a draft that is not valid yet.
import { type Quiz } from "@volumevisual/quiz-schema";
import type { Auth } from "../../auth/session.ts";
import type { Db } from "../../db/client.ts";
import { conflict, notFound } from "../../http/errors.ts";
import { parseDraft } from "../draft.ts";
import { readableQuizContent } from "../readable.ts";
import { versionContent } from "../versions.ts";

export interface ExportSource {
  quizId: string;
  /** "draft" or "v3": for the file name. */
  label: string;
  /** The parsed quiz, or null for a draft that is not valid yet. */
  quiz: Quiz | null;
  /** What the YAML export writes: the parsed quiz, or the draft as it is. */
  content: Quiz | Record<string, unknown>;
}

export async function exportSource(
  db: Db,
  auth: Pick<Auth, "userId" | "courseId">,
  quizId: string,
  version: number | undefined,
): Promise<ExportSource> {
  const readable = await readableQuizContent(db, auth, quizId);
  if (!readable) throw notFound("There is no such quiz you may export (it may have been deleted).");
  if (version !== undefined) {
    if (readable.courseId === null) throw notFound("A shipped quiz has no numbered versions; export it without one.");
    const { content } = await versionContent(db, quizId, version);
    return { quizId, label: `v${version}`, quiz: content, content };
  }
  const parsed = parseDraft(readable.content);
  // A shipped quiz's content is its current version; a course quiz's is its draft.
  const label = readable.courseId === null ? "current" : "draft";
  return parsed.ok
    ? { quizId, label, quiz: parsed.quiz, content: parsed.quiz }
    : { quizId, label, quiz: null, content: readable.content };
}

/** The valid quiz QTI and Moodle XML are written from, or 409 saying how to get one. */
export function validQuiz(source: ExportSource): Quiz {
  if (source.quiz) return source.quiz;
  throw conflict(
    "The draft has problems that keep it from being a valid quiz, so it cannot be written as QTI or Moodle XML. " +
      "Fix the problems the editor shows, or export a published version.",
    "draft_invalid",
  );
}
