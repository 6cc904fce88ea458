// Who may release scores, and release one question of a placement. Instructors always may; TAs only where the
// course's instructor turned Course.taCanRelease on. Every release route checks it here on the server (the web
// app's disabled buttons only explain it). Releasing a question shows its graded scores to their students before
// their attempts are released; once every question of an attempt is released, the attempt is released as a whole
// through quiz/grading.ts `release`, which sends its total to the LMS. Who released and when is in each reply and
// in one log line per release (apps/api/src/routes/dashboard-overview.ts).
import type { ReleasePermission, ReleaseReply } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { HttpError } from "../http/errors.ts";
import type { Logger } from "../logger.ts";
import { release, releaseScores } from "../quiz/grading.ts";

export const RELEASE_REFUSED =
  "Only the course's instructors may release scores here; an instructor can let teaching assistants release on " +
  "the grading overview page.";

export async function releasePermission(db: Db, auth: Auth): Promise<ReleasePermission> {
  const course = await db.course.findUniqueOrThrow({ where: { id: auth.courseId }, select: { taCanRelease: true } });
  const allowed = auth.role === "instructor" || (auth.role === "ta" && course.taCanRelease);
  return { allowed, reason: allowed ? null : RELEASE_REFUSED, taCanRelease: course.taCanRelease };
}

/** Throws 403 `release_not_allowed` unless the caller may release in their course. */
export async function assertMayRelease(db: Db, auth: Auth): Promise<void> {
  const p = await releasePermission(db, auth);
  if (!p.allowed) throw new HttpError(403, "release_not_allowed", RELEASE_REFUSED);
}

export async function setTaCanRelease(db: Db, courseId: string, taCanRelease: boolean): Promise<boolean> {
  const c = await db.course.update({ where: { id: courseId }, data: { taCanRelease }, select: { taCanRelease: true } });
  return c.taCanRelease;
}

export interface QuestionRelease {
  released: number;
  notGraded: number;
  attemptsReleased: string[];
}

/**
 * Shows one question's graded scores to the students of every submitted, not yet released attempt of the
 * placement, and releases each attempt whose questions are now all released (its total complete).
 */
export async function releaseQuestion(db: Db, placementId: string, questionId: string): Promise<QuestionRelease> {
  return db.$transaction(async (tx) => {
    // The same locks, in the same order, as quiz/grading.ts releaseScores, so two releases never deadlock and no
    // score changes under this one.
    await tx.$queryRaw`SELECT id FROM "Attempt"
      WHERE "resourceLinkId" = ${placementId}::uuid AND status = 'submitted' ORDER BY id FOR UPDATE`;
    const now = new Date();
    const updated = await tx.$queryRaw<{ attemptId: string }[]>`
      UPDATE "QuestionScore" s SET "releasedAt" = ${now}
      FROM "Attempt" a
      WHERE a.id = s."attemptId" AND a."resourceLinkId" = ${placementId}::uuid AND a.status = 'submitted'
        AND a."releasedAt" IS NULL AND s."questionId" = ${questionId} AND s.status = 'graded'
        AND s."releasedAt" IS NULL
      RETURNING s."attemptId"::text AS "attemptId"`;
    const [waiting] = await tx.$queryRaw<{ n: number }[]>`
      SELECT count(*)::int AS n FROM "QuestionScore" s JOIN "Attempt" a ON a.id = s."attemptId"
      WHERE a."resourceLinkId" = ${placementId}::uuid AND a.status = 'submitted' AND a."releasedAt" IS NULL
        AND s."questionId" = ${questionId} AND s.status <> 'graded'`;
    const ids = updated.map((u) => u.attemptId);
    const complete =
      ids.length === 0
        ? []
        : await tx.$queryRaw<{ id: string; userId: string; score: number | null; maxScore: number }[]>`
            SELECT a.id::text AS id, a."userId"::text AS "userId", a.score, a."maxScore" FROM "Attempt" a
            WHERE a.id = ANY(${ids}::uuid[]) AND a.score IS NOT NULL
              AND NOT EXISTS (SELECT 1 FROM "QuestionScore" s WHERE s."attemptId" = a.id AND s."releasedAt" IS NULL)
            ORDER BY a.id`;
    for (const a of complete) await release(tx, { ...a, resourceLinkId: placementId, releasedAt: null }, now);
    return { released: ids.length, notGraded: waiting?.n ?? 0, attemptsReleased: complete.map((a) => a.id) };
  });
}

/** Who released and when, for a release's reply. */
export const releaseAudit = (auth: Auth, at: Date) => ({
  by: { id: auth.userId, displayName: auth.displayName },
  at: at.toISOString(),
});

/**
 * The release routes of whole attempts (routes/placements.ts, routes/attempts.ts): checks the caller may release,
 * releases, and logs and answers who did it when.
 */
export async function releaseAttempts(
  db: Db,
  log: Logger,
  auth: Auth,
  placementId: string,
  attemptIds?: readonly string[],
): Promise<ReleaseReply> {
  await assertMayRelease(db, auth);
  const at = new Date();
  const result = await releaseScores(db, placementId, attemptIds);
  log.info(
    {
      audit: "release",
      placementId,
      byUserId: auth.userId,
      released: result.released,
      notReleased: result.notReleased.length,
    },
    "attempts released",
  );
  return { ...result, ...releaseAudit(auth, at) };
}
