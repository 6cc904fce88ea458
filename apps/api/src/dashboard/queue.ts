// One question across students, as a TA grades it (routes/dashboard-questions.ts): each student's latest submitted
// attempt, in the placement's stable random order (aliases.ts gradingOrderKey), with whether a person has reviewed
// its score and the groups of identical answers (groups.ts); accepting the grader's score (a review that keeps its
// points and source); and one score for a group of answers. Students are named by alias only for a TA when the
// placement grades anonymously: names never leave the server for them.
import type {
  AnswerGroup,
  GradingStudent,
  GroupScoreInput,
  GroupScoreResult,
  QuestionQueue,
  QueueItem,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { lockAttempt, refreshTotal, scoreQuestionIn, writeScore } from "../quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { parseCriteria, parseStoredImages } from "../quiz/score-views.ts";
import { parseOverrides } from "../quiz/settings.ts";
import { gradingOrderKey, studentAlias } from "./aliases.ts";
import { criteriaKey, groupAnswers, textKey, type Groupable } from "./groups.ts";

/** Whether this caller sees aliases only: a TA, where the placement grades anonymously. */
export function hidesNames(auth: Auth, placement: PlacementRow): boolean {
  return auth.role === "ta" && parseOverrides(placement.settings).anonymousGrading === true;
}

export async function gradingSalt(db: Db, placementId: string): Promise<string> {
  const row = await db.resourceLink.findUniqueOrThrow({ where: { id: placementId }, select: { gradingSalt: true } });
  return row.gradingSalt;
}

export function gradingStudent(salt: string, userId: string, displayName: string, hide: boolean): GradingStudent {
  const alias = studentAlias(salt, userId);
  return { label: hide ? alias : displayName, alias, name: hide ? null : displayName };
}

/** A person has looked at it: scored it by hand, or accepted the grader's score. */
export const isReviewed = (s: { source: string | null; reviewedById: string | null } | null) =>
  s !== null && (s.source === "staff" || s.reviewedById !== null);

interface LatestAttempt {
  id: string;
  userId: string;
  number: number;
  quizVersionId: string;
  displayName: string;
}

/** Each student's latest submitted attempt of the placement, in the stable random order of the placement's salt. */
export async function latestSubmitted(db: Db, placementId: string, salt: string): Promise<LatestAttempt[]> {
  const rows = await db.attempt.findMany({
    where: { resourceLinkId: placementId, status: "submitted" },
    select: { id: true, userId: true, number: true, quizVersionId: true, user: { select: { displayName: true } } },
    orderBy: [{ userId: "asc" }, { number: "desc" }],
  });
  const latest = new Map<string, LatestAttempt>();
  for (const r of rows)
    if (!latest.has(r.userId))
      latest.set(r.userId, {
        id: r.id,
        userId: r.userId,
        number: r.number,
        quizVersionId: r.quizVersionId,
        displayName: r.user.displayName,
      });
  const key = new Map([...latest.keys()].map((u) => [u, gradingOrderKey(salt, u)]));
  return [...latest.values()].sort((a, b) => (key.get(a.userId)! < key.get(b.userId)! ? -1 : 1));
}

/** The question as graded in this placement: of the newest attempt's quiz version, else the quiz's current one. */
async function questionOf(db: Db, placement: PlacementRow, attempts: readonly LatestAttempt[], questionId: string) {
  const versionId = attempts[0]?.quizVersionId ?? (await currentQuizVersionId(db, placement.quizId));
  const q = (await quizVersion(db, versionId)).questions.get(questionId);
  if (!q) throw notFound(`This quiz has no question "${questionId}".`);
  return q;
}

export async function questionQueue(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  questionId: string,
): Promise<QuestionQueue> {
  const salt = await gradingSalt(db, placement.id);
  const hide = hidesNames(auth, placement);
  const attempts = await latestSubmitted(db, placement.id, salt);
  const q = await questionOf(db, placement, attempts, questionId);
  const ids = attempts.map((a) => a.id);
  const [scores, answers] = await Promise.all([
    db.questionScore.findMany({
      where: { attemptId: { in: ids }, questionId },
      select: {
        attemptId: true,
        status: true,
        points: true,
        maxPoints: true,
        source: true,
        criteria: true,
        reviewedById: true,
      },
    }),
    q.kind === "text"
      ? db.answer.findMany({
          where: { attemptId: { in: ids }, questionId },
          select: { attemptId: true, questionId: true, version: true, schemaVersion: true, value: true, savedAt: true },
        })
      : Promise.resolve([]),
  ]);
  const scoreOf = new Map(scores.map((s) => [s.attemptId, s]));
  const textOf = new Map(
    answers.map((a) => {
      const v = storedAnswerValue(a);
      return [a.attemptId, v.kind === "text" ? v.text : ""];
    }),
  );

  // Only answers still to review group: a reviewed answer is done, and grouping it again would re-score it.
  const groupable: Groupable[] = attempts.flatMap((a) => {
    const s = scoreOf.get(a.id) ?? null;
    if (isReviewed(s)) return [];
    if (q.kind === "parameter-task") {
      const criteria = s && s.status !== "pending" ? parseCriteria(s.criteria) : [];
      const key = criteriaKey(criteria);
      return [
        { attemptId: a.id, key, summary: criteria.map((c) => `${c.label}: ${c.points}/${c.maxPoints}`).join("; ") },
      ];
    }
    if (q.kind === "text") {
      const text = textOf.get(a.id) ?? "";
      return [{ attemptId: a.id, key: textKey(text), summary: text.slice(0, 300) }];
    }
    return [];
  });
  const groups: AnswerGroup[] = groupAnswers(groupable);
  const groupOf = new Map(groups.flatMap((g) => g.attemptIds.map((id) => [id, g.id] as const)));

  const items: QueueItem[] = attempts.map((a) => {
    const s = scoreOf.get(a.id) ?? null;
    return {
      attemptId: a.id,
      attemptNumber: a.number,
      student: gradingStudent(salt, a.userId, a.displayName, hide),
      status: s?.status ?? null,
      points: s?.points ?? null,
      maxPoints: s?.maxPoints ?? q.points,
      source: s?.source ?? null,
      reviewed: isReviewed(s),
      groupId: groupOf.get(a.id) ?? null,
    };
  });
  return {
    question: { id: q.id, title: q.title ?? q.id, kind: q.kind, points: q.points },
    anonymous: parseOverrides(placement.settings).anonymousGrading === true,
    attempts: "latest-submitted",
    progress: { reviewed: items.filter((i) => i.reviewed).length, total: items.length },
    items,
    groups,
  };
}

/** The attempt, if it is a submitted attempt of this placement (else 404, as for an attempt of another course). */
export async function placementAttempt(db: Db, placement: PlacementRow, attemptId: string) {
  const a = await db.attempt.findUnique({
    where: { id: attemptId },
    select: {
      id: true,
      resourceLinkId: true,
      userId: true,
      number: true,
      status: true,
      quizVersionId: true,
      submittedAt: true,
      seed: true,
      user: { select: { displayName: true } },
    },
  });
  if (!a || a.resourceLinkId !== placement.id) throw notFound("No such attempt of this placement.");
  return a;
}

/**
 * Accepts the grader's score: marks it reviewed by this person, points, criteria and source unchanged (so no
 * ScoreChange is written: nothing changed). Only a score the grader (or the submit) decided in full can be
 * accepted: a pending one has nothing to accept yet, and one with a criterion left for a person needs that person.
 */
export async function acceptScore(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  attemptId: string,
  questionId: string,
): Promise<void> {
  await placementAttempt(db, placement, attemptId);
  await db.$transaction(async (tx) => {
    await lockAttempt(tx, attemptId);
    const s = await tx.questionScore.findUnique({ where: { attemptId_questionId: { attemptId, questionId } } });
    if (!s) throw notFound("This answer has no score yet.");
    if (s.status === "pending")
      throw conflict("The grader has not scored this answer yet; grade it by hand or wait.", "not_graded");
    if (s.status === "needs_review")
      throw conflict("A criterion of this answer waits for a person: give it points instead.", "needs_person");
    await writeScore(
      tx,
      { attemptId, questionId, maxPoints: s.maxPoints },
      {
        status: s.status,
        points: s.points,
        source: s.source,
        criteria: parseCriteria(s.criteria),
        feedback: s.feedback,
        answerVersion: s.answerVersion,
        // A person's score stored without its author (before writeScore required one) is now this person's: they
        // kept it.
        gradedById: s.gradedById ?? (s.source === "staff" ? auth.userId : null),
        images: parseStoredImages(s.images),
        adjustment: s.adjustment,
        reviewedById: auth.userId,
      },
      { source: s.source ?? "staff", byUserId: auth.userId, reason: "accepted the grader's score" },
    );
    await refreshTotal(tx, attemptId);
  });
}

/** One person's score for every answer of a group, in one transaction: all are scored or none. */
export async function scoreGroup(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  questionId: string,
  input: GroupScoreInput,
): Promise<GroupScoreResult> {
  const wanted = [...new Set(input.attemptIds)];
  if (wanted.length !== input.attemptIds.length) throw badRequest("an attempt is named twice", "duplicate_attempt");
  const rows = await db.attempt.findMany({
    where: { id: { in: wanted }, resourceLinkId: placement.id },
    select: { id: true },
  });
  if (rows.length !== wanted.length) throw notFound("An attempt of the group is not an attempt of this placement.");
  return db.$transaction(
    async (tx) => {
      const scores = [];
      // In id order, so two group scores over overlapping answers lock them in the same order.
      for (const id of [...wanted].sort())
        scores.push({ attemptId: id, ...(await scoreQuestionIn(tx, db, auth, id, questionId, input.score)) });
      const at = new Map(wanted.map((id, i) => [id, i]));
      scores.sort((a, b) => at.get(a.attemptId)! - at.get(b.attemptId)!);
      return { scores };
    },
    { timeout: 60_000 },
  );
}
