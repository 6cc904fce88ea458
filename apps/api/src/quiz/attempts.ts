// Starting and reading attempts. Every read first submits the caller's overdue attempts (the deadline rule is
// the server's; the periodic sweep in sweeper.ts catches the attempts nobody reads).
import { randomInt } from "node:crypto";
import {
  attemptOrder,
  toStudentQuiz,
  type AttemptSummary,
  type AttemptView,
  type EffectiveSettings,
  type GradingState,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { conflict } from "../http/errors.ts";
import { assertSurveyAllowsStart } from "../survey/placement-survey.ts";
import { attemptColumns, attemptFor, type AttemptRow, type PlacementRow } from "./access.ts";
import { answerRecord } from "./answers-read.ts";
import { quizForAttempt } from "./attempt-questions.ts";
import { keyRevealedTo, releasedResults } from "./results.ts";
import { currentQuizVersionId, quizVersion } from "./quiz-store.ts";
import { computeDeadline, effectiveSettings, parseOverrides } from "./settings.ts";
import { submitOverdue } from "./submit.ts";

const iso = (d: Date | null) => (d ? d.toISOString() : null);

export function gradingState(a: Pick<AttemptRow, "status" | "score">): GradingState {
  if (a.status === "in_progress") return "not_submitted";
  return a.score === null ? "pending" : "graded";
}

/** An attempt as its owner sees it: the score only once released. Staff see the score as soon as it exists. */
export function attemptSummary(a: AttemptRow, forStaff: boolean): AttemptSummary {
  return {
    id: a.id,
    placementId: a.resourceLinkId,
    number: a.number,
    status: a.status,
    startedAt: a.startedAt.toISOString(),
    deadlineAt: iso(a.deadlineAt),
    submittedAt: iso(a.submittedAt),
    submitReason: a.submitReason,
    gradingState: gradingState(a),
    releasedAt: iso(a.releasedAt),
    score: forStaff || a.releasedAt ? a.score : null,
    maxScore: a.maxScore,
  };
}

export interface PlacementContext {
  settings: EffectiveSettings;
  quizVersionId: string;
}

export async function placementSettings(db: Db, placement: PlacementRow): Promise<PlacementContext> {
  const quizVersionId = await currentQuizVersionId(db, placement.quizId);
  const { quiz } = await quizVersion(db, quizVersionId);
  return { settings: effectiveSettings(quiz.settings, parseOverrides(placement.settings)), quizVersionId };
}

export async function attemptsOf(db: Db, placementId: string, userId: string): Promise<AttemptRow[]> {
  await submitOverdue(db, { placementId, userId });
  return db.attempt.findMany({
    where: { resourceLinkId: placementId, userId },
    orderBy: { number: "asc" },
    select: attemptColumns,
  });
}

/** Starts an attempt, or returns the one already running (so a double click or a second device resumes it). */
export async function startAttempt(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
): Promise<{ attempt: AttemptRow; created: boolean }> {
  for (let tries = 0; ; tries++) {
    const attempts = await attemptsOf(db, placement.id, auth.userId);
    const running = attempts.find((a) => a.status === "in_progress");
    if (running) return { attempt: running, created: false };
    await assertSurveyAllowsStart(db, placement.id, auth.userId);
    const { settings, quizVersionId } = await placementSettings(db, placement);
    const accommodation = await db.accommodation.findUnique({
      where: { resourceLinkId_userId: { resourceLinkId: placement.id, userId: auth.userId } },
    });
    const now = new Date();
    if (settings.dueAt && new Date(settings.dueAt) <= now)
      throw conflict("This quiz was due; no new attempt can be started.", "past_due");
    const allowed =
      settings.attemptsAllowed === null ? null : settings.attemptsAllowed + (accommodation?.extraAttempts ?? 0);
    if (allowed !== null && attempts.length >= allowed)
      throw conflict(
        `You have used all ${allowed} attempt${allowed === 1 ? "" : "s"} of this quiz.`,
        "no_attempts_left",
      );
    const { maxScore } = await quizVersion(db, quizVersionId);
    try {
      const attempt = await db.attempt.create({
        data: {
          resourceLinkId: placement.id,
          userId: auth.userId,
          quizVersionId,
          number: attempts.length + 1,
          seed: randomInt(0, 2 ** 31 - 1),
          startedAt: now,
          deadlineAt: computeDeadline(now, settings, accommodation?.extraTimeMinutes ?? 0),
          maxScore,
        },
        select: attemptColumns,
      });
      return { attempt, created: true };
    } catch (err) {
      // Two starts raced for the same attempt number: the loser resumes the winner's attempt.
      if ((err as { code?: string }).code === "P2002" && tries < 3) continue;
      throw err;
    }
  }
}

/** Reads an attempt for the caller, submitting it first if its deadline has passed. */
export async function readAttemptFor(db: Db, auth: Auth, attemptId: string): Promise<AttemptRow> {
  const a = await attemptFor(db, auth, attemptId);
  if (a.status === "in_progress" && (await submitOverdue(db, { attemptId })) > 0)
    return attemptFor(db, auth, attemptId);
  return a;
}

export async function attemptView(db: Db, attempt: AttemptRow, forStaff: boolean): Promise<AttemptView> {
  const version = await quizVersion(db, attempt.quizVersionId);
  // The attempt's own variant of each parameter task: its prompt and graded aspects, and its key in the results.
  const quiz = quizForAttempt(version.quiz, attempt.seed);
  const answers = await db.answer.findMany({ where: { attemptId: attempt.id }, orderBy: { questionId: "asc" } });
  return {
    attempt: attemptSummary(attempt, forStaff),
    serverTime: new Date().toISOString(),
    quiz: toStudentQuiz(quiz, attemptOrder(quiz, attempt.seed)),
    answers: answers.map(answerRecord),
    // Staff hold the key anyway; a student gets it only when no attempt of theirs can still use it. Questions
    // released on their own show before the attempt is (quiz/results.ts).
    results:
      attempt.status === "submitted"
        ? await releasedResults(db, attempt, quiz, async () => forStaff || (await keyRevealedTo(db, attempt)))
        : null,
  };
}
