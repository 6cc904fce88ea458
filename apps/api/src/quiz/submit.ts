// Submitting an attempt, by the student, by the server at the deadline, or by staff. One transaction: it locks the
// attempt row (saves hold a share lock on it, so every save acknowledged before is included and every save after
// is refused), scores choice questions, queues parameter answers for the automatic grader, leaves text answers
// for a person, and writes the LMS outbox row. Submitting twice is harmless: the second call changes nothing.
import { scoreChoice, type AnswerValue, type Question, type SubmitReason } from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { notFound } from "../http/errors.ts";
import { storedAnswerValue } from "./answers-read.ts";
import { release, round } from "./grading.ts";
import { DEADLINE_GRACE_SECONDS, parseOverrides } from "./settings.ts";
import { quizVersion } from "./quiz-store.ts";
import { gradingGroup } from "../grading/jobs.ts";

interface ScoreRow {
  attemptId: string;
  questionId: string;
  status: "pending" | "graded";
  points: number | null;
  maxPoints: number;
  source: "auto" | null;
  answerVersion: number | null;
  feedback: string;
  gradedAt: Date | null;
}

function scoreAtSubmit(
  attemptId: string,
  q: Question,
  answer: { version: number; value: AnswerValue } | undefined,
  now: Date,
): ScoreRow {
  const base = { attemptId, questionId: q.id, maxPoints: q.points, answerVersion: answer?.version ?? null };
  const graded = (points: number, feedback = "") =>
    ({ ...base, status: "graded", points, source: "auto", feedback, gradedAt: now }) as const;
  if (q.kind === "single-choice" || q.kind === "multiple-choice") return graded(scoreChoice(q, answer?.value));
  const empty = !answer || (answer.value.kind === "text" && answer.value.text.trim() === "");
  if (empty) return graded(0, "No answer was saved.");
  return { ...base, status: "pending", points: null, source: null, feedback: "", gradedAt: null };
}

/** How close to the deadline a student's own submit counts as the time running out (the player's timer fires at
 * zero on its estimate of the server's clock, a round trip's uncertainty either side). */
export const DEADLINE_SUBMIT_TOLERANCE_MS = 1000;

/**
 * Why a submit request closes an attempt, by the server's clock only: staff close it; a student's submit at the
 * deadline (the player submits when its timer reaches zero, inside the save grace) is the time running out.
 */
export function submitReasonFor(staff: boolean, deadlineAt: Date | null, now: Date): SubmitReason {
  if (staff) return "staff";
  return deadlineAt && now.getTime() >= deadlineAt.getTime() - DEADLINE_SUBMIT_TOLERANCE_MS ? "deadline" : "student";
}

interface AttemptToSubmit {
  status: string;
  quizVersionId: string;
  resourceLinkId: string;
  userId: string;
  maxScore: number;
}

/**
 * Returns true if this call submitted the attempt, false if it already was submitted. With `skipLocked`, an attempt
 * another transaction holds is left alone (false) instead of waited for.
 */
export async function submitAttempt(
  db: Db,
  attemptId: string,
  reason: SubmitReason,
  options: { skipLocked?: boolean } = {},
): Promise<boolean> {
  return db.$transaction(async (tx) => {
    const rows = options.skipLocked
      ? await tx.$queryRaw<AttemptToSubmit[]>`SELECT status::text AS status, "quizVersionId", "resourceLinkId",
          "userId", "maxScore" FROM "Attempt" WHERE id = ${attemptId}::uuid FOR UPDATE SKIP LOCKED`
      : await tx.$queryRaw<AttemptToSubmit[]>`SELECT status::text AS status, "quizVersionId", "resourceLinkId",
          "userId", "maxScore" FROM "Attempt" WHERE id = ${attemptId}::uuid FOR UPDATE`;
    const a = rows[0];
    if (!a && options.skipLocked) return false;
    if (!a) throw notFound("No such attempt.");
    if (a.status === "submitted") return false;
    const { quiz } = await quizVersion(db, a.quizVersionId);
    const stored = await tx.answer.findMany({ where: { attemptId } });
    const answers = new Map(stored.map((s) => [s.questionId, { version: s.version, value: storedAnswerValue(s) }]));
    const now = new Date();
    const scores = quiz.questions.map((q) => scoreAtSubmit(attemptId, q, answers.get(q.id), now));
    const allGraded = scores.every((s) => s.status === "graded");
    const total = scores.reduce((sum, s) => sum + (s.points ?? 0), 0);
    const attempt = await tx.attempt.update({
      where: { id: attemptId },
      data: { status: "submitted", submittedAt: now, submitReason: reason, score: allGraded ? round(total) : null },
      include: { resourceLink: { select: { settings: true } } },
    });
    await tx.questionScore.createMany({ data: scores });
    await tx.scoreChange.createMany({
      data: scores.flatMap((s) =>
        s.status === "graded"
          ? [
              {
                attemptId,
                questionId: s.questionId,
                source: "auto" as const,
                newStatus: "graded" as const,
                newPoints: s.points,
                reason: s.feedback || "scored at submit",
              },
            ]
          : [],
      ),
    });
    const jobs = quiz.questions.flatMap((q) => {
      const answer = answers.get(q.id);
      return q.kind === "parameter-task" && answer
        ? [
            {
              attemptId,
              questionId: q.id,
              answerVersion: answer.version,
              quizVersionId: a.quizVersionId,
              groupKey: gradingGroup(q),
            },
          ]
        : [];
    });
    if (jobs.length > 0) await tx.gradingJob.createMany({ data: jobs });
    // AGS 2.0 Score: the LMS learns of the submission now, as waiting for the instructor (Canvas ignores
    // `Pending`), and of the score at release.
    await tx.gradeOutbox.create({
      data: {
        resourceLinkId: a.resourceLinkId,
        userId: a.userId,
        attemptId,
        scoreGiven: null,
        scoreMaximum: a.maxScore,
        activityProgress: "Submitted",
        gradingProgress: "PendingManual",
      },
    });
    if (allGraded && parseOverrides(attempt.resourceLink.settings).releasePolicy === "auto")
      await release(tx, attempt, now);
    return true;
  });
}

/**
 * Submits, as the deadline rule says, every running attempt matching `where` whose deadline (+ grace) passed. Reads
 * call it on their way (a staff list, a student's own attempts), so it never waits for an attempt another
 * transaction holds (a submit under way, a grader's transaction): that one is left to whoever holds it, or to the
 * next read or sweep (quiz/sweeper.ts, every 15 s). Waiting would hold the read's transaction past Prisma's limit
 * and fail the read (quiz/scoring-while-listing.int.test.ts).
 */
export async function submitOverdue(
  db: Db,
  where: { attemptId?: string; placementId?: string; userId?: string },
  limit = 100,
): Promise<number> {
  const rows = await db.$queryRaw<{ id: string }[]>`
    SELECT id FROM "Attempt"
    WHERE status = 'in_progress' AND "deadlineAt" + make_interval(secs => ${DEADLINE_GRACE_SECONDS}) < now()
      AND (${where.attemptId ?? null}::uuid IS NULL OR id = ${where.attemptId ?? null}::uuid)
      AND (${where.placementId ?? null}::uuid IS NULL OR "resourceLinkId" = ${where.placementId ?? null}::uuid)
      AND (${where.userId ?? null}::uuid IS NULL OR "userId" = ${where.userId ?? null}::uuid)
    ORDER BY "deadlineAt" LIMIT ${limit}`;
  let count = 0;
  for (const { id } of rows) if (await submitAttempt(db, id, "deadline", { skipLocked: true })) count++;
  return count;
}
