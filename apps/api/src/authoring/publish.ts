// Publishing a course quiz: the draft, valid, on the course's own data sets (publish-datasets.ts) and with its
// parameter tasks tested (publish-checks.ts), becomes the next immutable QuizVersion, and the quiz's currentHash
// points at it, so new attempts get it while running ones keep the version they reference (Attempt.quizVersionId).
// The hash is the one quiz files get (load-yaml.ts quizHash), so a version is identified by its content however it
// was made.
import { QUIZ_SCHEMA_VERSION, type PublishedVersion, type PublishRequest } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { conflict, unprocessable } from "../http/errors.ts";
import { quizHash } from "../quiz/load-yaml.ts";
import { courseQuizOr404 } from "./course-quizzes.ts";
import { draftObject, ownedDraft, parseDraft } from "./draft.ts";
import { publishBlockers } from "./publish-checks.ts";
import { foreignVolumeIssues } from "./publish-datasets.ts";
import { currentVersion } from "./versions.ts";

export interface Published {
  /** A new version (201), or an earlier one with the same content made current again (200). */
  created: boolean;
  version: PublishedVersion;
}

export async function publishCourseQuiz(
  db: Db,
  auth: Pick<Auth, "userId" | "courseId">,
  quizId: string,
  input: PublishRequest,
): Promise<Published> {
  const row = await courseQuizOr404(db, auth, quizId, { editable: true });
  const parsed = parseDraft(ownedDraft(draftObject(row.draft), row.id));
  if (!parsed.ok)
    throw unprocessable(
      `The draft has ${parsed.issues.length === 1 ? "1 problem" : `${parsed.issues.length} problems`} to fix before it can be published.`,
      "draft_invalid",
      { issues: parsed.issues },
    );
  const quiz = parsed.quiz;
  const foreign = await foreignVolumeIssues(db, auth.courseId, quiz);
  if (foreign.length > 0)
    throw unprocessable(
      `${foreign.length === 1 ? "A question uses a volume" : `${foreign.length} places use volumes`} not shared to this course; choose one of this course's data sets.`,
      "dataset_not_in_course",
      { issues: foreign },
    );
  const hash = quizHash(quiz);
  if (hash === row.currentHash)
    throw conflict(
      "Nothing changed since the version students get now; there is nothing to publish.",
      "nothing_changed",
    );
  if (!input.acceptUntestedOrUnfair) {
    const blockers = await publishBlockers(db, row.id, quiz);
    if (blockers.length > 0)
      throw conflict(
        `${blockers.length === 1 ? "A parameter task's rubric is" : `${blockers.length} parameter tasks' rubrics are`} untested or unfair; test ${blockers.length === 1 ? "it" : "them"}, or confirm to publish anyway.`,
        "rubric_unfair",
        { questions: blockers },
      );
  }
  const created = await db.$transaction(async (tx) => {
    // One publish of a quiz at a time, so that two cannot take the same number.
    await tx.$queryRaw`SELECT id FROM "Quiz" WHERE id = ${row.id} FOR UPDATE`;
    const same = await tx.quizVersion.findUnique({
      where: { quizId_contentHash: { quizId: row.id, contentHash: hash } },
      select: { id: true },
    });
    let made = false;
    if (!same) {
      const newest = await tx.quizVersion.aggregate({ where: { quizId: row.id }, _max: { number: true } });
      await tx.quizVersion.create({
        data: {
          quizId: row.id,
          contentHash: hash,
          schemaVersion: QUIZ_SCHEMA_VERSION,
          content: quiz,
          number: (newest._max.number ?? 0) + 1,
          publishedById: auth.userId,
          note: input.note,
        },
      });
      made = true;
    }
    // Content identical to an earlier version (a change undone) makes that version current again: a version is
    // its content, and the unique (quizId, contentHash) keeps one row per content.
    await tx.quiz.update({ where: { id: row.id }, data: { currentHash: hash, title: quiz.title } });
    return made;
  });
  const version = await currentVersion(db, { id: row.id, currentHash: hash });
  return { created, version: version! };
}
