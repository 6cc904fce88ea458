// Placement settings and deadlines. The effective settings are the quiz's own, overridden per placement by the
// instructor. An attempt's deadline is its start + time limit + the student's extra time, capped by the due
// date, and it is recomputed whenever the settings or an accommodation change, so changes reach attempts
// already running. The server enforces it; the player's timer only shows it.
import {
  PlacementOverridesSchema,
  type EffectiveSettings,
  type PlacementOverrides,
  type QuizSettings,
} from "@volumevisual/quiz-schema";
import type { Db } from "../db/client.ts";
import { quizVersion } from "./quiz-store.ts";

/** Saves arriving this long after the deadline still count (they were sent in time); then the attempt closes. */
export const DEADLINE_GRACE_SECONDS = 5;

type Tx = Parameters<Parameters<Db["$transaction"]>[0]>[0];

export function parseOverrides(json: unknown): PlacementOverrides {
  const parsed = PlacementOverridesSchema.safeParse(json);
  return parsed.success ? parsed.data : {};
}

export function effectiveSettings(quiz: QuizSettings, overrides: PlacementOverrides): EffectiveSettings {
  return {
    attemptsAllowed: overrides.attemptsAllowed !== undefined ? overrides.attemptsAllowed : quiz.attemptsAllowed,
    timeLimitMinutes: overrides.timeLimitMinutes !== undefined ? overrides.timeLimitMinutes : quiz.timeLimitMinutes,
    dueAt: normalizeInstant(overrides.dueAt !== undefined ? overrides.dueAt : quiz.dueAt),
    // Scores wait for staff unless the instructor lets the grader's scores out as soon as an attempt is graded.
    releasePolicy: overrides.releasePolicy ?? "hold",
    // A quiz that says it never reveals its answers keeps them, whatever a placement says (quiz/reveal.ts).
    revealAnswers: quiz.revealAnswersAfterRelease ? (overrides.revealAnswers ?? "after_due_date") : "never",
    anonymousGrading: overrides.anonymousGrading ?? false,
  };
}

function normalizeInstant(s: string | null): string | null {
  return s === null ? null : new Date(s).toISOString();
}

export function computeDeadline(startedAt: Date, settings: EffectiveSettings, extraTimeMinutes: number): Date | null {
  const due = settings.dueAt === null ? null : new Date(settings.dueAt);
  const limit =
    settings.timeLimitMinutes === null
      ? null
      : new Date(startedAt.getTime() + (settings.timeLimitMinutes + extraTimeMinutes) * 60_000);
  if (due && limit) return due < limit ? due : limit;
  return due ?? limit;
}

/** Recomputes the deadlines of running attempts of a placement (of one student, when given), in a transaction. */
export async function recomputeDeadlines(tx: Tx, db: Db, placementId: string, userId?: string): Promise<number> {
  const placement = await tx.resourceLink.findUniqueOrThrow({ where: { id: placementId }, select: { settings: true } });
  const overrides = parseOverrides(placement.settings);
  const attempts = await tx.attempt.findMany({
    where: { resourceLinkId: placementId, status: "in_progress", ...(userId && { userId }) },
    select: { id: true, userId: true, startedAt: true, quizVersionId: true, deadlineAt: true },
  });
  if (attempts.length === 0) return 0;
  const accommodations = await tx.accommodation.findMany({
    where: { resourceLinkId: placementId, userId: { in: [...new Set(attempts.map((a) => a.userId))] } },
  });
  const extra = new Map(accommodations.map((a) => [a.userId, a.extraTimeMinutes]));
  let changed = 0;
  for (const a of attempts) {
    const { quiz } = await quizVersion(db, a.quizVersionId);
    const deadline = computeDeadline(
      a.startedAt,
      effectiveSettings(quiz.settings, overrides),
      extra.get(a.userId) ?? 0,
    );
    if ((deadline?.getTime() ?? null) === (a.deadlineAt?.getTime() ?? null)) continue;
    await tx.attempt.update({ where: { id: a.id }, data: { deadlineAt: deadline } });
    changed++;
  }
  return changed;
}
