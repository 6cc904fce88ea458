// Quiz placements as the API shows them, the instructor's settings for them, and accommodations.
import type {
  QuestionCounts,
  Accommodation,
  AccommodationInput,
  Placement,
  PlacementOverrides,
  StaffAttempt,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { releaseScores } from "./grading.ts";
import { notFound } from "../http/errors.ts";
import { isStaff, type PlacementRow } from "./access.ts";
import { attemptSummary, attemptsOf, placementSettings } from "./attempts.ts";
import { quizVersion } from "./quiz-store.ts";
import { parseOverrides, recomputeDeadlines } from "./settings.ts";
import { submitOverdue } from "./submit.ts";

export async function placementView(db: Db, auth: Auth, p: PlacementRow): Promise<Placement> {
  const { settings, quizVersionId } = await placementSettings(db, p);
  const { quiz, maxScore } = await quizVersion(db, quizVersionId);
  const view: Placement = {
    id: p.id,
    title: p.title || quiz.title,
    quiz: {
      id: quiz.id,
      title: quiz.title,
      description: quiz.description,
      questionCount: quiz.questions.length,
      maxScore,
    },
    settings,
  };
  if (isStaff(auth)) return { ...view, overrides: parseOverrides(p.settings) };
  const attempts = await attemptsOf(db, p.id, auth.userId);
  const acc = await db.accommodation.findUnique({
    where: { resourceLinkId_userId: { resourceLinkId: p.id, userId: auth.userId } },
  });
  const allowed = settings.attemptsAllowed === null ? null : settings.attemptsAllowed + (acc?.extraAttempts ?? 0);
  return {
    ...view,
    me: {
      extraTimeMinutes: acc?.extraTimeMinutes ?? 0,
      extraAttempts: acc?.extraAttempts ?? 0,
      attemptsLeft: allowed === null ? null : Math.max(0, allowed - attempts.length),
      attempts: attempts.map((a) => attemptSummary(a, false)),
    },
  };
}

export async function coursePlacements(db: Db, courseId: string): Promise<PlacementRow[]> {
  const rows = await db.resourceLink.findMany({
    where: { courseId, kind: "quiz", quizId: { not: null } },
    orderBy: { createdAt: "asc" },
    select: { id: true, courseId: true, title: true, quizId: true, settings: true },
  });
  return rows.flatMap((r) => (r.quizId ? [{ ...r, quizId: r.quizId }] : []));
}

/**
 * Replaces the placement's overrides and applies them to attempts already running. Turning automatic release on
 * releases the attempts that are fully graded already, as it would have had it been on.
 */
export async function setOverrides(db: Db, placementId: string, overrides: PlacementOverrides): Promise<void> {
  await db.$transaction(async (tx) => {
    await tx.resourceLink.update({ where: { id: placementId }, data: { settings: overrides } });
    await recomputeDeadlines(tx, db, placementId);
  });
  if (overrides.releasePolicy === "auto") await releaseScores(db, placementId);
}

async function assertStudentOfCourse(db: Db, courseId: string, userId: string): Promise<void> {
  const e = await db.enrollment.findUnique({ where: { userId_courseId: { userId, courseId } } });
  if (!e || e.role !== "student") throw notFound("No such student in this course.");
}

function accommodationView(a: {
  userId: string;
  extraTimeMinutes: number;
  extraAttempts: number;
  note: string;
  updatedAt: Date;
  user: { displayName: string };
}): Accommodation {
  return {
    userId: a.userId,
    displayName: a.user.displayName,
    extraTimeMinutes: a.extraTimeMinutes,
    extraAttempts: a.extraAttempts,
    note: a.note,
    updatedAt: a.updatedAt.toISOString(),
  };
}

export async function listAccommodations(db: Db, placementId: string): Promise<Accommodation[]> {
  const rows = await db.accommodation.findMany({
    where: { resourceLinkId: placementId },
    include: { user: { select: { displayName: true } } },
    orderBy: { updatedAt: "asc" },
  });
  return rows.map(accommodationView);
}

export async function putAccommodation(
  db: Db,
  p: PlacementRow,
  userId: string,
  input: AccommodationInput,
): Promise<Accommodation> {
  await assertStudentOfCourse(db, p.courseId, userId);
  return db.$transaction(async (tx) => {
    const row = await tx.accommodation.upsert({
      where: { resourceLinkId_userId: { resourceLinkId: p.id, userId } },
      create: { resourceLinkId: p.id, userId, ...input },
      update: input,
      include: { user: { select: { displayName: true } } },
    });
    await recomputeDeadlines(tx, db, p.id, userId);
    return accommodationView(row);
  });
}

export async function deleteAccommodation(db: Db, p: PlacementRow, userId: string): Promise<void> {
  await db.$transaction(async (tx) => {
    const { count } = await tx.accommodation.deleteMany({ where: { resourceLinkId: p.id, userId } });
    if (count === 0) throw notFound("This student has no accommodation here.");
    await recomputeDeadlines(tx, db, p.id, userId);
  });
}

/** Per attempt: questions waiting for the grader, waiting for a person's review, and answers whose grading failed. */
export async function questionCounts(db: Db, attemptIds: string[]): Promise<(attemptId: string) => QuestionCounts> {
  const waiting = await db.questionScore.groupBy({
    by: ["attemptId", "status"],
    where: { attemptId: { in: attemptIds }, status: { not: "graded" } },
    _count: true,
  });
  const failed = await db.gradingJob.groupBy({
    by: ["attemptId"],
    where: { attemptId: { in: attemptIds }, status: "failed", regradeId: null },
    _count: true,
  });
  const count = (attemptId: string, status: string) =>
    waiting.find((w) => w.attemptId === attemptId && w.status === status)?._count ?? 0;
  return (attemptId) => ({
    pending: count(attemptId, "pending"),
    needsReview: count(attemptId, "needs_review"),
    gradingFailed: failed.find((f) => f.attemptId === attemptId)?._count ?? 0,
  });
}

export async function staffAttemptList(db: Db, placementId: string): Promise<StaffAttempt[]> {
  await submitOverdue(db, { placementId });
  const rows = await db.attempt.findMany({
    where: { resourceLinkId: placementId },
    orderBy: [{ startedAt: "asc" }],
    include: { user: { select: { id: true, displayName: true } } },
  });
  const counts = await questionCounts(
    db,
    rows.map((a) => a.id),
  );
  return rows.map((a) => ({
    ...attemptSummary(a, true),
    student: { id: a.user.id, displayName: a.user.displayName },
    questions: counts(a.id),
  }));
}
