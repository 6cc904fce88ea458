// Students' regrade requests. After release (the attempt's, or that question's own: Attempt.releasedAt or
// QuestionScore.releasedAt) the attempt's student asks staff to look again at one question, optionally one
// criterion of its rubric, with a message; one open request per question at a time (checked under the attempt's
// row lock, which every score change also takes). Staff see the placement's queue; a TA resolves (a reply, and
// optionally a new score for the question or the request's criterion, written through writeScore with the
// request's id so the score history shows why, and refreshTotal, which sends a released attempt's new total to the
// LMS) or escalates it with a note; an escalated request is resolved by an instructor only.
import type {
  NewRegradeRequest,
  Question,
  RegradeRequest,
  RegradeRequestQueue,
  ResolveRegradeRequest,
  StaffRegradeRequest,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import type { Prisma } from "../generated/prisma/client.ts";
import { badRequest, conflict, forbidden, notFound } from "../http/errors.ts";
import { attemptFor, isStaff, placementFor } from "../quiz/access.ts";
import { lockAttempt, refreshTotal, round, writeScore, type Tx } from "../quiz/grading.ts";
import { quizVersion } from "../quiz/quiz-store.ts";
import { parseCriteria } from "../quiz/score-views.ts";
import { parseOverrides } from "../quiz/settings.ts";
import { studentAlias } from "./aliases.ts";

type RequestRow = Prisma.RegradeRequestGetPayload<object>;

const iso = (d: Date | null) => (d ? d.toISOString() : null);

/** The criterion a request may name: a parameter task's rubric criterion, or a rubric item of a text question
 * (apps/api/src/dashboard/rubric-items.ts); choice questions have none. Its label, or an error saying why not. */
async function criterionLabel(
  db: Db | Tx,
  placementId: string,
  question: Question,
  criterionId: string,
): Promise<string> {
  if (question.kind === "single-choice" || question.kind === "multiple-choice")
    throw badRequest("A choice question has no criteria; ask about the question as a whole.", "unknown_criterion");
  if (question.kind === "parameter-task") {
    const c = question.rubric.criteria.find((r) => r.id === criterionId);
    if (c) return c.label;
  } else if (isUuid(criterionId)) {
    const item = await db.rubricItem.findFirst({
      where: { id: criterionId, resourceLinkId: placementId, questionId: question.id },
      select: { description: true },
    });
    if (item) return item.description;
  }
  throw badRequest(`Question ${question.id} has no criterion "${criterionId}".`, "unknown_criterion");
}

const isUuid = (s: string) => /^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$/.test(s);

/** Labels of the criteria named by these requests (per attempt quiz version and placement). */
async function labels(db: Db, rows: readonly (RequestRow & { quizVersionId: string })[]): Promise<Map<string, string>> {
  const out = new Map<string, string>();
  const itemIds = rows.flatMap((r) => (r.criterionId && isUuid(r.criterionId) ? [r.criterionId] : []));
  const items = new Map(
    (await db.rubricItem.findMany({ where: { id: { in: itemIds } }, select: { id: true, description: true } })).map(
      (i) => [i.id, i.description],
    ),
  );
  for (const r of rows) {
    if (!r.criterionId) continue;
    const { questions } = await quizVersion(db, r.quizVersionId);
    const q = questions.get(r.questionId);
    const label =
      q?.kind === "parameter-task"
        ? q.rubric.criteria.find((c) => c.id === r.criterionId)?.label
        : items.get(r.criterionId);
    out.set(r.id, label ?? r.criterionId);
  }
  return out;
}

function studentView(r: RequestRow, label: string | null): RegradeRequest {
  return {
    id: r.id,
    attemptId: r.attemptId,
    questionId: r.questionId,
    criterionId: r.criterionId,
    criterionLabel: label,
    message: r.message,
    status: r.status,
    createdAt: r.createdAt.toISOString(),
    reply: r.status === "resolved" ? r.reply : "",
    resolvedAt: iso(r.resolvedAt),
    oldPoints: r.oldPoints,
    newPoints: r.status === "resolved" ? r.newPoints : null,
  };
}

/** Whether the student sees this question's score: the attempt is released, or the question on its own. */
async function released(tx: Tx, attempt: { releasedAt: Date | null }, attemptId: string, questionId: string) {
  if (attempt.releasedAt) return true;
  const s = await tx.questionScore.findUnique({
    where: { attemptId_questionId: { attemptId, questionId } },
    select: { releasedAt: true },
  });
  return (s?.releasedAt ?? null) !== null;
}

export async function createRegradeRequest(
  db: Db,
  auth: Auth,
  attemptId: string,
  input: NewRegradeRequest,
): Promise<RegradeRequest> {
  const attempt = await attemptFor(db, auth, attemptId);
  if (attempt.userId !== auth.userId) throw notFound("No such attempt.");
  return db.$transaction(async (tx) => {
    const locked = await lockAttempt(tx, attempt.id);
    const { questions } = await quizVersion(db, locked.quizVersionId);
    const question = questions.get(input.questionId);
    if (!question) throw notFound(`This quiz has no question "${input.questionId}".`);
    const now = await tx.attempt.findUniqueOrThrow({ where: { id: attempt.id }, select: { releasedAt: true } });
    if (locked.status !== "submitted" || !(await released(tx, now, attempt.id, question.id)))
      throw conflict(
        "You can ask for a regrade once this question's score is released; it is not released yet.",
        "not_released",
      );
    const label =
      input.criterionId === null ? null : await criterionLabel(tx, attempt.resourceLinkId, question, input.criterionId);
    const open = await tx.regradeRequest.findFirst({
      where: { attemptId: attempt.id, questionId: question.id, status: { in: ["open", "escalated"] } },
      select: { id: true },
    });
    if (open)
      throw conflict(
        "You already have an open regrade request for this question; wait for its answer before asking again.",
        "regrade_request_open",
      );
    const score = await tx.questionScore.findUnique({
      where: { attemptId_questionId: { attemptId: attempt.id, questionId: question.id } },
      select: { points: true },
    });
    const row = await tx.regradeRequest.create({
      data: {
        resourceLinkId: attempt.resourceLinkId,
        attemptId: attempt.id,
        questionId: question.id,
        criterionId: input.criterionId,
        message: input.message,
        oldPoints: score?.points ?? null,
      },
    });
    return studentView(row, label);
  });
}

/** An attempt's requests, oldest first: for its student, or staff of its course. */
export async function attemptRegradeRequests(db: Db, auth: Auth, attemptId: string): Promise<RegradeRequest[]> {
  const attempt = await attemptFor(db, auth, attemptId);
  const rows = await db.regradeRequest.findMany({
    where: { attemptId: attempt.id },
    orderBy: [{ createdAt: "asc" }, { id: "asc" }],
  });
  const named = await labels(
    db,
    rows.map((r) => ({ ...r, quizVersionId: attempt.quizVersionId })),
  );
  return rows.map((r) => studentView(r, named.get(r.id) ?? null));
}

export async function regradeRequestQueue(db: Db, auth: Auth, placementId: string): Promise<RegradeRequestQueue> {
  const placement = await placementFor(db, auth, placementId);
  const rows = await db.regradeRequest.findMany({
    where: { resourceLinkId: placement.id },
    include: {
      attempt: {
        select: {
          number: true,
          userId: true,
          quizVersionId: true,
          user: { select: { id: true, displayName: true } },
          scores: { select: { questionId: true, points: true, maxPoints: true, criteria: true } },
        },
      },
    },
  });
  const staffIds = [...new Set(rows.flatMap((r) => [r.escalatedById, r.resolvedById].filter((x) => x !== null)))];
  const staff = new Map(
    (await db.user.findMany({ where: { id: { in: staffIds } }, select: { id: true, displayName: true } })).map((u) => [
      u.id,
      u,
    ]),
  );
  const named = await labels(
    db,
    rows.map((r) => ({ ...r, quizVersionId: r.attempt.quizVersionId })),
  );
  const salt = await db.resourceLink.findUniqueOrThrow({ where: { id: placement.id }, select: { gradingSalt: true } });
  const hideNames = auth.role === "ta" && parseOverrides(placement.settings).anonymousGrading === true;
  const requests: StaffRegradeRequest[] = rows.map((r) => {
    const s = r.attempt.scores.find((x) => x.questionId === r.questionId);
    const criterion = r.criterionId ? parseCriteria(s?.criteria).find((c) => c.id === r.criterionId) : undefined;
    const who = (id: string | null) => (id ? (staff.get(id) ?? null) : null);
    return {
      ...studentView(r, named.get(r.id) ?? null),
      reply: r.reply,
      newPoints: r.newPoints,
      student: {
        id: r.attempt.user.id,
        displayName: hideNames ? studentAlias(salt.gradingSalt, r.attempt.userId) : r.attempt.user.displayName,
      },
      attemptNumber: r.attempt.number,
      escalationNote: r.escalationNote,
      escalatedBy: who(r.escalatedById),
      escalatedAt: iso(r.escalatedAt),
      resolvedBy: who(r.resolvedById),
      score: { points: s?.points ?? null, maxPoints: s?.maxPoints ?? 0 },
      criterionScore: criterion ? { points: criterion.points, maxPoints: criterion.maxPoints } : null,
    };
  });
  const rank = (r: StaffRegradeRequest) => (r.status === "resolved" ? 1 : 0);
  requests.sort((a, b) => {
    if (rank(a) !== rank(b)) return rank(a) - rank(b);
    const t = a.status === "resolved" ? (b.resolvedAt ?? "").localeCompare(a.resolvedAt ?? "") : 0;
    return t !== 0 ? t : a.createdAt.localeCompare(b.createdAt) || a.id.localeCompare(b.id);
  });
  const count = (status: RequestRow["status"]) => rows.filter((r) => r.status === status).length;
  return { counts: { open: count("open"), escalated: count("escalated"), resolved: count("resolved") }, requests };
}

/** A request of the caller's course, or 404. */
async function requestFor(db: Db | Tx, auth: Auth, requestId: string) {
  const r = await db.regradeRequest.findUnique({
    where: { id: requestId },
    include: { resourceLink: { select: { courseId: true } } },
  });
  if (!r || r.resourceLink.courseId !== auth.courseId || !isStaff(auth)) throw notFound("No such regrade request.");
  return r;
}

export async function escalateRegradeRequest(db: Db, auth: Auth, requestId: string, note: string): Promise<void> {
  await requestFor(db, auth, requestId);
  const moved = await db.regradeRequest.updateMany({
    where: { id: requestId, status: "open" },
    data: { status: "escalated", escalationNote: note, escalatedById: auth.userId, escalatedAt: new Date() },
  });
  if (moved.count === 0)
    throw conflict("Only an open request can be passed to the instructor; this one is not open.", "not_open");
}

export async function resolveRegradeRequest(
  db: Db,
  auth: Auth,
  requestId: string,
  input: ResolveRegradeRequest,
): Promise<void> {
  const found = await requestFor(db, auth, requestId);
  await db.$transaction(async (tx) => {
    // The attempt's row lock first, as every score change takes it; then the request, so that of two people
    // resolving it at once the second finds it resolved and writes nothing.
    await lockAttempt(tx, found.attemptId);
    const r = await tx.regradeRequest.findUniqueOrThrow({ where: { id: requestId } });
    if (r.status === "resolved") throw conflict("This request has already been resolved.", "already_resolved");
    if (r.status === "escalated" && auth.role !== "instructor")
      throw forbidden("This request was passed to the instructor; only an instructor can resolve it.");
    const key = { attemptId: r.attemptId, questionId: r.questionId };
    const score = await tx.questionScore.findUnique({ where: { attemptId_questionId: key } });
    let newPoints = score?.points ?? null;
    if (input.score) {
      if (!score) throw conflict("This question has no score to change yet.", "not_scored");
      const criteria = parseCriteria(score.criteria);
      let points: number;
      let adjustment = score.adjustment;
      let reason: string;
      if (input.score.target === "criterion") {
        const c = r.criterionId ? criteria.find((x) => x.id === r.criterionId) : undefined;
        if (!c)
          throw badRequest(
            "This request names no criterion of the question's score; give a new score for the question instead.",
            "unknown_criterion",
          );
        if (input.score.points > c.maxPoints)
          throw badRequest(`Criterion "${c.label}" is worth at most ${c.maxPoints} points.`);
        reason = `regrade request, criterion "${c.label}" ${c.points} → ${input.score.points}: ${input.reply}`;
        c.points = input.score.points;
        c.pending = false;
        points = Math.min(score.maxPoints, Math.max(0, round(criteria.reduce((n, x) => n + x.points, 0) + adjustment)));
      } else {
        if (input.score.points > score.maxPoints)
          throw badRequest(`This question is worth at most ${score.maxPoints} points.`);
        points = round(input.score.points);
        // The criteria (or rubric items) stay as they were; the difference becomes the free adjustment, so the
        // parts still add up to the points.
        adjustment = round(adjustment + points - (score.points ?? 0));
        reason = `regrade request: ${input.reply}`;
      }
      await writeScore(
        tx,
        { ...key, maxPoints: score.maxPoints },
        {
          status: "graded",
          points,
          source: "staff",
          criteria,
          feedback: score.feedback,
          answerVersion: score.answerVersion,
          gradedById: auth.userId,
          adjustment,
          reviewedById: auth.userId,
        },
        { source: "staff", byUserId: auth.userId, regradeRequestId: r.id, reason },
      );
      await refreshTotal(tx, r.attemptId);
      newPoints = points;
    }
    await tx.regradeRequest.update({
      where: { id: r.id },
      data: { status: "resolved", reply: input.reply, resolvedById: auth.userId, resolvedAt: new Date(), newPoints },
    });
  });
}

/** One request as staff see it (the queue's entry). */
export async function staffRegradeRequest(db: Db, auth: Auth, requestId: string): Promise<StaffRegradeRequest> {
  const r = await requestFor(db, auth, requestId);
  const queue = await regradeRequestQueue(db, auth, r.resourceLinkId);
  const entry = queue.requests.find((x) => x.id === requestId);
  if (!entry) throw notFound("No such regrade request.");
  return entry;
}
