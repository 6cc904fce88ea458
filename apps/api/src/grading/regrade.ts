// Regrading a question (or every automatically scored question) of a placement with the rubrics and keys of a
// quiz version: the current one after the quiz file changed, or any version staff choose. A regrade is a preview
// first: every submitted answer gets a RegradeItem with its old score and the new one (choice questions at once;
// parameter answers by the grader, as jobs behind the submitted answers' jobs). Applying writes exactly the
// previewed scores, with their history, except where a person scored the question: that score is kept and shown
// as kept. Nothing changes until staff apply.
import {
  CriterionResultSchema,
  GradingFailureReasonSchema,
  questionForAttempt,
  scoreChoice,
  type Question,
  type Regrade,
  type RegradeList,
  type NewRegrade,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import { storedAnswerValue } from "../quiz/answers-read.ts";
import { lockAttempt, refreshTotal, writeScore, type Tx } from "../quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { StoredImagesSchema } from "../quiz/score-views.ts";
import { REGRADE_PRIORITY, gradingGroup } from "./jobs.ts";

/** What decides a question's score; when it differs between versions, answers graded with the old one can change. */
function gradingContent(q: Question): unknown {
  switch (q.kind) {
    case "parameter-task":
      return [q.points, q.rubric, q.reference, q.scene.dataset, q.scene.panel];
    case "single-choice":
    case "multiple-choice":
      return [q.points, q.kind, q.correct, q.kind === "multiple-choice" ? q.partialCredit : null];
    case "text":
      return null;
  }
}

const regradable = (q: Question) => q.kind !== "text";

/** A failed item's reason, stored as "<reason>: <detail>". */
function failureOf(stored: string | null): Regrade["items"][number]["failure"] {
  if (!stored) return null;
  const at = stored.indexOf(": ");
  const reason = GradingFailureReasonSchema.safeParse(at < 0 ? stored : stored.slice(0, at));
  return reason.success ? { reason: reason.data, detail: at < 0 ? "" : stored.slice(at + 2) } : null;
}

/** The stored result of a preview item, applied as it is. */
const ResultSchema = z.object({
  status: z.enum(["pending", "needs_review", "graded"]),
  points: z.number(),
  criteria: z.array(CriterionResultSchema),
  feedback: z.string(),
  images: StoredImagesSchema.nullable().optional(),
});

export async function createRegrade(
  db: Db,
  auth: Auth,
  placement: { id: string; quizId: string },
  request: NewRegrade,
): Promise<string> {
  const versionId = request.quizVersionId ?? (await currentQuizVersionId(db, placement.quizId));
  const versionRow = await db.quizVersion.findUnique({ where: { id: versionId }, select: { quizId: true } });
  if (!versionRow || versionRow.quizId !== placement.quizId)
    throw notFound("That quiz version is not a version of this placement's quiz.");
  const target = await quizVersion(db, versionId);
  const questions = request.questionId
    ? [target.questions.get(request.questionId)].filter((q): q is Question => q !== undefined)
    : target.quiz.questions.filter(regradable);
  if (request.questionId && questions.length === 0)
    throw notFound(`This quiz version has no question "${request.questionId}".`);
  if (questions.some((q) => !regradable(q)))
    throw badRequest(
      `Question ${request.questionId} is a text question; a person scores it, so there is nothing to regrade.`,
    );

  const attempts = await db.attempt.findMany({
    where: { resourceLinkId: placement.id, status: "submitted" },
    select: { id: true, quizVersionId: true, seed: true },
  });
  return db.$transaction(async (tx) => {
    const regrade = await tx.regrade.create({
      data: {
        resourceLinkId: placement.id,
        questionId: request.questionId ?? null,
        quizVersionId: versionId,
        reason: request.reason,
        requestedById: auth.userId,
      },
    });
    for (const a of attempts) {
      const own = await quizVersion(db, a.quizVersionId);
      for (const q of questions) {
        const was = own.questions.get(q.id);
        if (!was || was.kind !== q.kind) continue; // the attempt's own quiz had no such question
        if (was.points !== q.points)
          throw badRequest(
            `Question ${q.id} is worth ${was.points} points in the attempts' version and ${q.points} in this one; a regrade cannot change what a question is worth.`,
          );
        // Each attempt is regraded on its own variant (the worker reads it the same way, grading/worker.ts).
        await addItem(tx, regrade.id, versionId, a.id, questionForAttempt(q, a.seed));
      }
    }
    const pending = await tx.regradeItem.count({ where: { regradeId: regrade.id, status: "pending" } });
    if (pending === 0) await tx.regrade.update({ where: { id: regrade.id }, data: { status: "ready" } });
    return regrade.id;
  });
}

async function addItem(tx: Tx, regradeId: string, versionId: string, attemptId: string, q: Question): Promise<void> {
  const [score, answer] = await Promise.all([
    tx.questionScore.findUnique({ where: { attemptId_questionId: { attemptId, questionId: q.id } } }),
    tx.answer.findUnique({ where: { attemptId_questionId: { attemptId, questionId: q.id } } }),
  ]);
  const base = {
    regradeId,
    attemptId,
    questionId: q.id,
    oldPoints: score?.points ?? null,
    oldSource: score?.source ?? null,
  };
  const value = answer ? storedAnswerValue(answer) : undefined;
  if (q.kind === "single-choice" || q.kind === "multiple-choice") {
    const points = scoreChoice(q, value);
    await tx.regradeItem.create({
      data: {
        ...base,
        status: "ready",
        newPoints: points,
        result: { status: "graded", points, criteria: [], feedback: "" },
      },
    });
    return;
  }
  if (q.kind !== "parameter-task") return;
  if (!answer || value?.kind !== "parameter-task") {
    const result = { status: "graded", points: 0, criteria: [], feedback: "No answer was saved." };
    await tx.regradeItem.create({ data: { ...base, status: "ready", newPoints: 0, result } });
    return;
  }
  await tx.regradeItem.create({ data: { ...base, status: "pending" } });
  await tx.gradingJob.create({
    data: {
      attemptId,
      questionId: q.id,
      answerVersion: answer.version,
      quizVersionId: versionId,
      regradeId,
      groupKey: gradingGroup(q),
      priority: REGRADE_PRIORITY,
    },
  });
}

export async function regradeView(db: Db, placementId: string, regradeId: string): Promise<Regrade> {
  const r = await db.regrade.findUnique({ where: { id: regradeId } });
  if (!r || r.resourceLinkId !== placementId) throw notFound("No such regrade of this placement.");
  const items = await db.regradeItem.findMany({ where: { regradeId }, orderBy: [{ questionId: "asc" }] });
  const attempts = new Map(
    (
      await db.attempt.findMany({
        where: { id: { in: [...new Set(items.map((i) => i.attemptId))] } },
        select: { id: true, number: true, user: { select: { id: true, displayName: true } } },
      })
    ).map((a) => [a.id, a]),
  );
  const current = new Map(
    (
      await db.questionScore.findMany({
        where: { attemptId: { in: [...attempts.keys()] } },
        select: { attemptId: true, questionId: true, source: true, points: true },
      })
    ).map((s) => [`${s.attemptId}/${s.questionId}`, s]),
  );
  const views = items
    .map((i) => {
      const a = attempts.get(i.attemptId)!;
      const now = current.get(`${i.attemptId}/${i.questionId}`);
      const kept = r.status === "applied" ? i.oldSource === "staff" : now?.source === "staff";
      const result = ResultSchema.safeParse(i.result);
      const newStatus = result.success ? result.data.status : null;
      const changes = i.status === "ready" && !kept && (i.newPoints !== i.oldPoints || newStatus === "needs_review");
      return {
        attemptId: i.attemptId,
        attemptNumber: a.number,
        questionId: i.questionId,
        student: a.user,
        state: i.status,
        oldPoints: i.oldPoints,
        oldSource: i.oldSource,
        newPoints: i.newPoints,
        newStatus,
        kept,
        changes,
        failure: failureOf(i.reason),
      };
    })
    .sort(
      (x, y) => x.student.displayName.localeCompare(y.student.displayName) || x.questionId.localeCompare(y.questionId),
    );
  return {
    ...summary(r, views),
    items: views,
  };
}

function summary(
  r: {
    id: string;
    resourceLinkId: string;
    questionId: string | null;
    quizVersionId: string;
    reason: string;
    status: Regrade["state"];
    createdAt: Date;
    appliedAt: Date | null;
  },
  items: { state: string; changes: boolean; kept: boolean }[],
): Omit<Regrade, "items"> {
  return {
    id: r.id,
    placementId: r.resourceLinkId,
    questionId: r.questionId,
    quizVersionId: r.quizVersionId,
    reason: r.reason,
    state: r.status,
    createdAt: r.createdAt.toISOString(),
    appliedAt: r.appliedAt?.toISOString() ?? null,
    counts: {
      total: items.length,
      ready: items.filter((i) => i.state === "ready").length,
      failed: items.filter((i) => i.state === "failed").length,
      changes: items.filter((i) => i.changes).length,
      kept: items.filter((i) => i.kept).length,
    },
  };
}

/** Applies a ready preview: every ready item's score, except those a person scored; returns how many changed. */
export async function applyRegrade(db: Db, auth: Auth, placementId: string, regradeId: string): Promise<void> {
  await db.$transaction(
    async (tx) => {
      const rows = await tx.$queryRaw<
        { status: string; resourceLinkId: string; reason: string; quizVersionId: string }[]
      >`
        SELECT status::text AS status, "resourceLinkId", reason, "quizVersionId" FROM "Regrade"
        WHERE id = ${regradeId}::uuid FOR UPDATE`;
      const r = rows[0];
      if (!r || r.resourceLinkId !== placementId) throw notFound("No such regrade of this placement.");
      if (r.status === "applied") throw conflict("This regrade was applied already.", "already_applied");
      if (r.status === "cancelled") throw conflict("This regrade was cancelled.", "cancelled");
      if (r.status !== "ready")
        throw conflict(
          "The grader is still working on this preview; apply it once every answer is graded.",
          "not_ready",
        );
      const target = await quizVersion(db, r.quizVersionId);
      const items = await tx.regradeItem.findMany({
        where: { regradeId, status: "ready" },
        orderBy: { attemptId: "asc" },
      });
      const touched = new Set<string>();
      for (const item of items) {
        const result = ResultSchema.safeParse(item.result);
        const q = target.questions.get(item.questionId);
        if (!result.success || !q) continue;
        await lockAttempt(tx, item.attemptId);
        const score = await tx.questionScore.findUnique({
          where: { attemptId_questionId: { attemptId: item.attemptId, questionId: item.questionId } },
          select: { source: true, answerVersion: true },
        });
        if (score?.source === "staff") {
          await tx.regradeItem.update({
            where: {
              regradeId_attemptId_questionId: { regradeId, attemptId: item.attemptId, questionId: item.questionId },
            },
            data: { oldSource: "staff" },
          });
          continue;
        }
        const source = q.kind === "parameter-task" ? "grader" : "auto";
        await writeScore(
          tx,
          { attemptId: item.attemptId, questionId: item.questionId, maxPoints: q.points },
          {
            status: result.data.status,
            points: result.data.points,
            source,
            criteria: result.data.criteria,
            feedback: result.data.feedback,
            answerVersion: score?.answerVersion ?? null,
            gradedById: null,
            ...(result.data.images !== undefined && { images: result.data.images }),
          },
          {
            source,
            byUserId: auth.userId,
            regradeId,
            reason: `regrade${r.reason ? `: ${r.reason}` : ""}`,
          },
        );
        touched.add(item.attemptId);
      }
      for (const attemptId of touched) await refreshTotal(tx, attemptId);
      await tx.regrade.update({
        where: { id: regradeId },
        data: { status: "applied", appliedAt: new Date(), appliedById: auth.userId },
      });
    },
    { timeout: 60_000 },
  );
}

export async function cancelRegrade(db: Db, placementId: string, regradeId: string): Promise<void> {
  const r = await db.regrade.findUnique({ where: { id: regradeId }, select: { resourceLinkId: true, status: true } });
  if (!r || r.resourceLinkId !== placementId) throw notFound("No such regrade of this placement.");
  if (r.status === "applied")
    throw conflict("An applied regrade cannot be cancelled; regrade again instead.", "already_applied");
  await db.$transaction([
    db.regrade.update({ where: { id: regradeId }, data: { status: "cancelled" } }),
    // Its answers still waiting for the grader need not be graded any more.
    db.gradingJob.deleteMany({ where: { regradeId, status: { in: ["queued", "failed"] } } }),
  ]);
}

/** A placement's regrades, and the questions whose rubric or key changed since its answers were graded. */
export async function regradeList(db: Db, placement: { id: string; quizId: string }): Promise<RegradeList> {
  const currentId = await currentQuizVersionId(db, placement.quizId);
  const current = await quizVersion(db, currentId);
  const rows = await db.regrade.findMany({
    where: { resourceLinkId: placement.id },
    orderBy: { createdAt: "desc" },
    take: 50,
  });
  const regrades = [];
  for (const r of rows) {
    const items = await db.regradeItem.findMany({
      where: { regradeId: r.id },
      select: { status: true, newPoints: true, oldPoints: true, oldSource: true },
    });
    regrades.push(
      summary(
        r,
        items.map((i) => ({
          state: i.status,
          kept: i.oldSource === "staff",
          changes: i.status === "ready" && i.oldSource !== "staff" && i.newPoints !== i.oldPoints,
        })),
      ),
    );
  }
  // Which version graded each (attempt, question): the attempt's own, unless a regrade applied another since.
  const attempts = await db.attempt.findMany({
    where: { resourceLinkId: placement.id, status: "submitted" },
    select: { id: true, quizVersionId: true },
  });
  const applied = await db.regradeItem.findMany({
    where: { regrade: { resourceLinkId: placement.id, status: "applied" }, status: "ready" },
    select: { attemptId: true, questionId: true, regrade: { select: { quizVersionId: true, appliedAt: true } } },
    orderBy: { regrade: { appliedAt: "asc" } },
  });
  const gradedWith = new Map<string, string>();
  for (const a of attempts) for (const q of current.quiz.questions) gradedWith.set(`${a.id}/${q.id}`, a.quizVersionId);
  for (const i of applied) gradedWith.set(`${i.attemptId}/${i.questionId}`, i.regrade.quizVersionId);
  const changed = new Map<string, { attempts: number; from: Set<string> }>();
  for (const [key, versionId] of gradedWith) {
    if (versionId === currentId) continue;
    const questionId = key.slice(key.indexOf("/") + 1);
    const now = current.questions.get(questionId);
    const then = (await quizVersion(db, versionId)).questions.get(questionId);
    if (!now || !then || !regradable(now) || now.kind !== then.kind) continue;
    if (JSON.stringify(gradingContent(now)) === JSON.stringify(gradingContent(then))) continue;
    const entry = changed.get(questionId) ?? { attempts: 0, from: new Set<string>() };
    entry.attempts++;
    entry.from.add(versionId);
    changed.set(questionId, entry);
  }
  return {
    regrades,
    rubricChanged: [...changed].map(([questionId, c]) => ({
      questionId,
      attempts: c.attempts,
      fromVersionIds: [...c.from],
    })),
    currentVersionId: currentId,
  };
}
