// Scores of submitted attempts, whoever gives them (the server at submit, the automatic grader, a regrade, a
// person), and their release to students and, through the outbox, to the LMS. Every change goes through
// `writeScore`, which keeps the history (ScoreChange: who or what, when, old to new, why), and `refreshTotal`,
// which keeps the attempt's total and releases it when the placement's policy says so. A person's score is final
// over the automatic grader's: the grader and regrades never replace a `staff` score (grading/finish-job.ts).
import type {
  CriterionResult,
  ParameterTask,
  QuestionScore,
  ReleaseResult,
  ScoreHistory,
  ScoreInput,
  ScoreSource,
  ScoreStatus,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { Prisma } from "../generated/prisma/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import { attemptQuestion } from "./attempt-questions.ts";
import { scoresOf, type StoredImages } from "./score-views.ts";
import { parseOverrides } from "./settings.ts";
import { quizVersion } from "./quiz-store.ts";

export type Tx = Parameters<Parameters<Db["$transaction"]>[0]>[0];

/** Points to the thousandth: sums of criteria stay exact to read. */
export function round(points: number): number {
  return Math.round(points * 1000) / 1000;
}

export interface ScoreWrite {
  status: ScoreStatus;
  points: number | null;
  source: ScoreSource | null;
  criteria: CriterionResult[];
  feedback: string;
  answerVersion: number | null;
  /** The person who gave a `staff` score (required for one); null for the grader and the submit. */
  gradedById: string | null;
  /** The grader's images; left out, the stored ones stay. */
  images?: StoredImages | null;
  /** Free points a person adds or takes on top of criteria or rubric items (already included in `points`); left
   * out, the stored adjustment stays. */
  adjustment?: number;
  /** The person who reviewed this score (kept or changed it); left out, the stored review stays. */
  reviewedById?: string | null;
}

export interface ScoreChangeNote {
  source: ScoreSource;
  byUserId?: string | null;
  regradeId?: string | null;
  /** The student's regrade request this change resolves. */
  regradeRequestId?: string | null;
  reason: string;
}

/**
 * Writes one question's score and, when its points or status change, a ScoreChange. The caller holds the attempt's
 * row lock and calls `refreshTotal` once after its writes.
 */
export async function writeScore(
  tx: Tx,
  key: { attemptId: string; questionId: string; maxPoints: number },
  next: ScoreWrite,
  note: ScoreChangeNote,
): Promise<void> {
  // A person's score always names that person: the score cards and the history show who gave it, and a staff
  // score without its author would read as anyone's (grader-state.ts scoreSummary).
  if (next.source === "staff" && !next.gradedById)
    throw new Error(`a person's score of ${key.questionId} must name its author (gradedById)`);
  const where = { attemptId_questionId: { attemptId: key.attemptId, questionId: key.questionId } };
  const before = await tx.questionScore.findUnique({ where, select: { status: true, points: true } });
  const { images, reviewedById, ...rest } = next;
  const now = new Date();
  const data = {
    ...rest,
    gradedAt: now,
    ...(images !== undefined && { images: images ?? Prisma.DbNull }),
    ...(reviewedById !== undefined && { reviewedById, reviewedAt: reviewedById ? now : null }),
  };
  await tx.questionScore.upsert({
    where,
    create: { attemptId: key.attemptId, questionId: key.questionId, maxPoints: key.maxPoints, ...data },
    update: data,
  });
  if (before && before.status === next.status && before.points === next.points) return;
  await tx.scoreChange.create({
    data: {
      attemptId: key.attemptId,
      questionId: key.questionId,
      source: note.source,
      byUserId: note.byUserId ?? null,
      regradeId: note.regradeId ?? null,
      regradeRequestId: note.regradeRequestId ?? null,
      oldStatus: before?.status ?? null,
      newStatus: next.status,
      oldPoints: before?.points ?? null,
      newPoints: next.points,
      reason: note.reason.slice(0, 2000),
    },
  });
}

function criteriaPoints(q: ParameterTask, given: NonNullable<ScoreInput["criteria"]>): CriterionResult[] {
  const byId = new Map(given.map((c) => [c.id, c]));
  for (const c of given)
    if (!q.rubric.criteria.some((r) => r.id === c.id))
      throw badRequest(`question ${q.id} has no rubric criterion "${c.id}"`, "unknown_criterion");
  return q.rubric.criteria.map((r) => {
    const c = byId.get(r.id);
    if (!c) throw badRequest(`give points for every criterion of question ${q.id}; "${r.id}" is missing`);
    if (c.points > r.points) throw badRequest(`criterion "${r.id}" is worth at most ${r.points} points`);
    return { id: r.id, label: r.label, points: c.points, maxPoints: r.points, comment: c.comment, pending: false };
  });
}

interface AttemptForTotal {
  id: string;
  resourceLinkId: string;
  userId: string;
  score: number | null;
  maxScore: number;
  releasedAt: Date | null;
}

/**
 * Recomputes the attempt's total (null while any question waits for the grader or a person). A released attempt
 * reports the new total to the LMS; a fully graded one is released at once when its placement releases
 * automatically.
 */
export async function refreshTotal(tx: Tx, attemptId: string): Promise<void> {
  const scores = await tx.questionScore.findMany({ where: { attemptId }, select: { status: true, points: true } });
  const total = scores.every((s) => s.status === "graded")
    ? round(scores.reduce((n, s) => n + (s.points ?? 0), 0))
    : null;
  const a = await tx.attempt.update({
    where: { id: attemptId },
    data: { score: total },
    include: { resourceLink: { select: { settings: true } } },
  });
  if (total === null) return;
  if (a.releasedAt) await writeReleasedGrade(tx, a);
  else if (parseOverrides(a.resourceLink.settings).releasePolicy === "auto") await release(tx, a, new Date());
}

/**
 * Releases a fully graded attempt: students see their scores, and the LMS gets the final grade. Each question's
 * `releasedAt` is set too, so "released" means one thing per score whether it came by question or by attempt
 * (apps/api/src/dashboard/release.ts).
 */
export async function release(tx: Tx, a: AttemptForTotal, now: Date): Promise<void> {
  await tx.attempt.update({ where: { id: a.id }, data: { releasedAt: now } });
  await tx.questionScore.updateMany({ where: { attemptId: a.id, releasedAt: null }, data: { releasedAt: now } });
  await writeReleasedGrade(tx, a);
}

async function writeReleasedGrade(tx: Tx, a: AttemptForTotal): Promise<void> {
  await tx.gradeOutbox.create({
    data: {
      resourceLinkId: a.resourceLinkId,
      userId: a.userId,
      attemptId: a.id,
      scoreGiven: a.score,
      scoreMaximum: a.maxScore,
      activityProgress: "Completed",
      gradingProgress: "FullyGraded",
    },
  });
}

/** Locks a submitted-or-running attempt's row for a score change. */
export async function lockAttempt(
  tx: Tx,
  attemptId: string,
): Promise<{ status: string; quizVersionId: string; seed: number }> {
  const rows = await tx.$queryRaw<{ status: string; quizVersionId: string; seed: number }[]>`
    SELECT status::text AS status, "quizVersionId", seed FROM "Attempt" WHERE id = ${attemptId}::uuid FOR UPDATE`;
  const row = rows[0];
  if (!row) throw notFound("No such attempt.");
  return row;
}

export async function scoreQuestion(
  db: Db,
  auth: Auth,
  attemptId: string,
  questionId: string,
  input: ScoreInput,
): Promise<QuestionScore> {
  return db.$transaction((tx) => scoreQuestionIn(tx, db, auth, attemptId, questionId, input));
}

/** Clamps a total to the question's 0..max: a free adjustment may not take a score below none or above full. */
export function clampPoints(points: number, max: number): number {
  return round(Math.min(max, Math.max(0, points)));
}

/** A person's score inside the caller's transaction (several answers of a group share one). */
export async function scoreQuestionIn(
  tx: Tx,
  db: Db,
  auth: Auth,
  attemptId: string,
  questionId: string,
  input: ScoreInput,
): Promise<QuestionScore> {
  const a = await lockAttempt(tx, attemptId);
  if (a.status !== "submitted") throw conflict("Only submitted attempts can be scored.", "not_submitted");
  const { questions } = await quizVersion(db, a.quizVersionId);
  // Criteria points are checked against the rubric of the attempt's own variant.
  const q = attemptQuestion(questions, questionId, a.seed);
  if (!q) throw notFound(`This quiz has no question "${questionId}".`);
  const adjustment = input.adjustment ?? 0;
  let criteria: CriterionResult[] = [];
  let points: number;
  if (input.criteria) {
    if (q.kind !== "parameter-task") throw badRequest(`question ${q.id} has no rubric; give points instead`);
    criteria = criteriaPoints(q, input.criteria);
    points = clampPoints(criteria.reduce((n, c) => n + c.points, 0) + adjustment, q.points);
    if (input.points !== undefined && Math.abs(input.points - points) > 1e-9)
      throw badRequest(`points (${input.points}) must equal the sum of the criteria and the adjustment (${points})`);
  } else {
    points = input.points ?? 0;
    if (points > q.points) throw badRequest(`question ${q.id} is worth at most ${q.points} points`);
    points = clampPoints(points + adjustment, q.points);
  }
  const answer = await tx.answer.findUnique({
    where: { attemptId_questionId: { attemptId, questionId } },
    select: { version: true },
  });
  const why = input.feedback || "scored by hand";
  await writeScore(
    tx,
    { attemptId, questionId, maxPoints: q.points },
    {
      status: "graded",
      points,
      source: "staff",
      criteria,
      feedback: input.feedback,
      gradedById: auth.userId,
      answerVersion: answer?.version ?? null,
      adjustment,
      // Scoring by hand is a review: the person looked at the answer and decided.
      reviewedById: auth.userId,
    },
    { source: "staff", byUserId: auth.userId, reason: adjustment ? `${why} (adjustment ${adjustment})` : why },
  );
  await refreshTotal(tx, attemptId);
  const score = (await scoresOf(tx, attemptId)).find((s) => s.questionId === questionId);
  if (!score) throw new Error("score vanished inside its transaction");
  return score;
}

/** Every change of one question's score, oldest first. */
export async function scoreHistory(db: Db, attemptId: string, questionId: string): Promise<ScoreHistory> {
  const rows = await db.scoreChange.findMany({
    where: { attemptId, questionId },
    orderBy: [{ at: "asc" }, { id: "asc" }],
  });
  const ids = [...new Set(rows.flatMap((r) => (r.byUserId ? [r.byUserId] : [])))];
  const people = new Map(
    (await db.user.findMany({ where: { id: { in: ids } }, select: { id: true, displayName: true } })).map((u) => [
      u.id,
      u,
    ]),
  );
  return {
    changes: rows.map((r) => ({
      at: r.at.toISOString(),
      source: r.source,
      by: r.byUserId ? (people.get(r.byUserId) ?? null) : null,
      regradeId: r.regradeId,
      oldStatus: r.oldStatus,
      newStatus: r.newStatus,
      oldPoints: r.oldPoints,
      newPoints: r.newPoints,
      reason: r.reason,
    })),
  };
}

/** Releases fully graded, submitted attempts of a placement (all, or those named); already released ones stay. */
export async function releaseScores(
  db: Db,
  placementId: string,
  attemptIds?: readonly string[],
): Promise<ReleaseResult> {
  return db.$transaction(async (tx) => {
    // Only submitted attempts are locked: running ones keep saving undisturbed.
    const rows = await tx.$queryRaw<
      { id: string; score: number | null; releasedAt: Date | null; userId: string; maxScore: number }[]
    >`SELECT id, score, "releasedAt", "userId", "maxScore" FROM "Attempt"
      WHERE "resourceLinkId" = ${placementId}::uuid AND status = 'submitted' ORDER BY id FOR UPDATE`;
    const wanted = attemptIds ? new Set(attemptIds) : null;
    const result: ReleaseResult = { released: [], notReleased: [] };
    if (wanted) {
      const submitted = new Set(rows.map((r) => r.id));
      const others = await tx.attempt.findMany({
        where: { id: { in: [...wanted].filter((id) => !submitted.has(id)) }, resourceLinkId: placementId },
        select: { id: true },
      });
      const running = new Set(others.map((o) => o.id));
      for (const id of wanted)
        if (!submitted.has(id))
          result.notReleased.push({
            attemptId: id,
            reason: running.has(id) ? "not submitted yet" : "not an attempt of this placement",
          });
    }
    const now = new Date();
    for (const a of rows) {
      if (wanted && !wanted.has(a.id)) continue;
      if (a.score === null) {
        const waiting = await tx.questionScore.groupBy({
          by: ["status"],
          where: { attemptId: a.id, status: { not: "graded" } },
          _count: true,
        });
        const count = (s: ScoreStatus) => waiting.find((w) => w.status === s)?._count ?? 0;
        const parts = [
          count("pending") > 0 ? `${count("pending")} question(s) wait for grading` : null,
          count("needs_review") > 0 ? `${count("needs_review")} question(s) need review by a person` : null,
        ].filter((p): p is string => p !== null);
        result.notReleased.push({ attemptId: a.id, reason: parts.join("; ") });
        continue;
      }
      if (!a.releasedAt) await release(tx, { ...a, resourceLinkId: placementId }, now);
      result.released.push(a.id);
    }
    return result;
  });
}
