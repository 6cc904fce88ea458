// Rubric items of a text question in one placement (prisma/schema.prisma RubricItem), and scoring answers with them.
// An answer's score lists its items as criteria (`item-<id>`: the description as the label, the item's points), so
// the student's released results (apps/api/src/quiz/results.ts) show each applied item's description and points and
// nothing else of it: never the grader note, never an item the answer does not have. Every score goes through
// writeScore + refreshTotal (apps/api/src/quiz/grading.ts). Only text questions have items: a parameter task's
// `manual` criterion is scored on its own criteria row (apps/api/src/quiz/grading.ts scoreQuestion).
import {
  rubricPoints,
  type CriterionResult,
  type NewRubricItem,
  type QuestionScore,
  type RubricItem,
  type RubricScoreInput,
  type RubricState,
  type Question,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { lockAttempt, refreshTotal, writeScore, type Tx } from "../quiz/grading.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import { parseCriteria, scoresOf } from "../quiz/score-views.ts";

const ITEM_PREFIX = "item-";
/** The criterion id under which an answer's score lists an item. */
export const itemCriterionId = (itemId: string) => `${ITEM_PREFIX}${itemId}`;
const ADJUSTMENT_ID = "adjustment";

/** The question in the placement's current quiz version; items exist for text questions only. */
export async function textQuestion(db: Db, placement: PlacementRow, questionId: string): Promise<Question> {
  const { questions } = await quizVersion(db, await currentQuizVersionId(db, placement.quizId));
  const q = questions.get(questionId);
  if (!q) throw notFound(`This quiz has no question "${questionId}".`);
  if (q.kind !== "text")
    throw badRequest(`Rubric items are for text questions; question ${q.id} is a ${q.kind}.`, "not_text_question");
  return q;
}

export interface ItemRow {
  id: string;
  questionId: string;
  position: number;
  points: number;
  description: string;
  graderNote: string;
  version: number;
  deletedAt: Date | null;
}

/** Items with their versions and the names of who changed them. */
export async function itemViews(db: Db | Tx, rows: readonly ItemRow[]): Promise<RubricItem[]> {
  const versions = await db.rubricItemVersion.findMany({
    where: { itemId: { in: rows.map((r) => r.id) } },
    orderBy: [{ itemId: "asc" }, { version: "asc" }],
  });
  const ids = [...new Set(versions.flatMap((v) => (v.changedById ? [v.changedById] : [])))];
  const people = new Map(
    (await db.user.findMany({ where: { id: { in: ids } }, select: { id: true, displayName: true } })).map((u) => [
      u.id,
      u,
    ]),
  );
  return rows.map((r) => ({
    id: r.id,
    questionId: r.questionId,
    position: r.position,
    points: r.points,
    description: r.description,
    graderNote: r.graderNote,
    version: r.version,
    deletedAt: r.deletedAt?.toISOString() ?? null,
    versions: versions
      .filter((v) => v.itemId === r.id)
      .map((v) => ({
        version: v.version,
        points: v.points,
        description: v.description,
        graderNote: v.graderNote,
        changedBy: v.changedById ? (people.get(v.changedById) ?? null) : null,
        reason: v.reason,
        at: v.at.toISOString(),
      })),
  }));
}

/** The columns an ItemRow reads. */
export const itemColumns = {
  id: true,
  questionId: true,
  position: true,
  points: true,
  description: true,
  graderNote: true,
  version: true,
  deletedAt: true,
} as const;

/**
 * The items an answer has: those applied to it (RubricItemGrade) that its score still lists. A person who scored
 * the answer by hand afterwards (no items in the criteria) replaced them, so an item edit leaves that score alone.
 */
export function appliedItemIds(grades: readonly { itemId: string }[], criteria: unknown): string[] {
  const listed = new Set(parseCriteria(criteria).map((c) => c.id));
  return grades.filter((g) => listed.has(itemCriterionId(g.itemId))).map((g) => g.itemId);
}

/** The criteria a score with these items lists (in the items' order), and the adjustment when there is one. */
export function itemCriteria(
  items: readonly Pick<ItemRow, "id" | "points" | "description">[],
  adjustment: number,
): CriterionResult[] {
  const rows: CriterionResult[] = items.map((i) => ({
    id: itemCriterionId(i.id),
    label: i.description,
    points: i.points,
    maxPoints: Math.max(i.points, 0),
    comment: "",
    pending: false,
  }));
  if (adjustment !== 0)
    rows.push({
      id: ADJUSTMENT_ID,
      label: "Adjustment",
      points: adjustment,
      maxPoints: Math.max(adjustment, 0),
      comment: "",
      pending: false,
    });
  return rows;
}

const signed = (n: number) => (n >= 0 ? `+${n}` : `${n}`);

/** The ScoreChange reason of a score from items: each item's points and description, and the adjustment. */
export function itemsReason(items: readonly Pick<ItemRow, "points" | "description">[], adjustment: number): string {
  const parts = items.map((i) => `${signed(i.points)} "${i.description}"`);
  const what = parts.length > 0 ? `rubric items: ${parts.join(", ")}` : "rubric items: none";
  return adjustment !== 0 ? `${what}; adjustment ${signed(adjustment)}` : what;
}

/** The attempts of this placement, submitted, each with the question's points in its quiz version (text only). */
async function attemptsToScore(
  db: Db,
  tx: Tx,
  placementId: string,
  questionId: string,
  attemptIds: readonly string[],
): Promise<Map<string, number>> {
  const rows = await tx.attempt.findMany({
    where: { id: { in: [...attemptIds] }, resourceLinkId: placementId },
    select: { id: true, status: true, quizVersionId: true },
  });
  const found = new Map(rows.map((r) => [r.id, r]));
  const maxPoints = new Map<string, number>();
  for (const id of attemptIds) {
    const a = found.get(id);
    if (!a) throw notFound(`No attempt ${id} in this placement.`);
    if (a.status !== "submitted") throw conflict("Only submitted attempts can be scored.", "not_submitted");
    const q = (await quizVersion(db, a.quizVersionId)).questions.get(questionId);
    if (!q || q.kind !== "text") throw badRequest(`Attempt ${id} has no text question "${questionId}".`);
    maxPoints.set(id, q.points);
  }
  return maxPoints;
}

/** What the rubric panel shows for a question and some of its answers. */
/**
 * The first time staff open a text question's rubric in a placement, the items its author wrote (TextQuestion
 * `rubricItems`) become the placement's items. Only then: once the question has had items (removed ones stay as
 * rows), staff own them, and removing them all does not bring the author's back.
 */
export async function seedItemsFromQuiz(db: Db, placementId: string, q: Question): Promise<void> {
  if (q.kind !== "text" || !q.rubricItems || q.rubricItems.length === 0) return;
  const authored = q.rubricItems;
  const where = { resourceLinkId: placementId, questionId: q.id };
  if ((await db.rubricItem.count({ where })) > 0) return;
  await db.$transaction(async (tx) => {
    // The same lock createItem takes: two people opening the question at once seed it once.
    await tx.$queryRaw`SELECT id FROM "ResourceLink" WHERE id = ${placementId}::uuid FOR NO KEY UPDATE`;
    if ((await tx.rubricItem.count({ where })) > 0) return;
    for (const [position, item] of authored.entries()) {
      const row = await tx.rubricItem.create({
        data: {
          ...where,
          position,
          points: item.points,
          description: item.description,
          graderNote: item.graderNote ?? "",
        },
        select: itemColumns,
      });
      await tx.rubricItemVersion.create({
        data: {
          itemId: row.id,
          version: 1,
          points: row.points,
          description: row.description,
          graderNote: row.graderNote,
          reason: "from the quiz",
        },
      });
    }
  });
}

export async function rubricState(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  questionId: string,
  attemptIds: readonly string[],
): Promise<RubricState> {
  const q = await textQuestion(db, placement, questionId);
  await seedItemsFromQuiz(db, placement.id, q);
  const attempts = await db.attempt.findMany({
    where: { id: { in: [...attemptIds] }, resourceLinkId: placement.id },
    select: { id: true },
  });
  if (attempts.length !== new Set(attemptIds).size) throw notFound("No such attempt in this placement.");
  const [scores, grades] = await Promise.all([
    db.questionScore.findMany({ where: { attemptId: { in: [...attemptIds] }, questionId } }),
    db.rubricItemGrade.findMany({ where: { attemptId: { in: [...attemptIds] }, questionId } }),
  ]);
  const views = new Map<string, QuestionScore | null>();
  for (const id of attemptIds) views.set(id, (await scoresOf(db, id)).find((s) => s.questionId === questionId) ?? null);
  const answers = attemptIds.map((attemptId) => {
    const s = scores.find((r) => r.attemptId === attemptId);
    return {
      score: views.get(attemptId) ?? null,
      attemptId,
      itemIds: appliedItemIds(
        grades.filter((g) => g.attemptId === attemptId),
        s?.criteria ?? [],
      ),
      adjustment: s?.adjustment ?? 0,
      feedback: s?.feedback ?? "",
      points: s?.points ?? null,
      maxPoints: s?.maxPoints ?? q.points,
    };
  });
  const applied = [...new Set(answers.flatMap((a) => a.itemIds))];
  const rows = await db.rubricItem.findMany({
    where: { resourceLinkId: placement.id, questionId, OR: [{ deletedAt: null }, { id: { in: applied } }] },
    orderBy: [{ position: "asc" }, { createdAt: "asc" }],
    select: itemColumns,
  });
  // Removed items an answer still has come after the offered ones, so the keys 1-9, 0 stay on offered items.
  rows.sort((a, b) => Number(a.deletedAt !== null) - Number(b.deletedAt !== null));
  return {
    questionId,
    maxPoints: q.points,
    items: await itemViews(db, rows),
    answers,
    canEdit: auth.role === "instructor",
  };
}

export async function createItem(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  questionId: string,
  input: NewRubricItem,
): Promise<RubricItem> {
  await textQuestion(db, placement, questionId);
  const row = await db.$transaction(async (tx) => {
    // Two TAs adding items at once must not get the same position: the placement's row orders them.
    await tx.$queryRaw`SELECT id FROM "ResourceLink" WHERE id = ${placement.id}::uuid FOR NO KEY UPDATE`;
    const last = await tx.rubricItem.aggregate({
      where: { resourceLinkId: placement.id, questionId },
      _max: { position: true },
    });
    const item = await tx.rubricItem.create({
      data: {
        resourceLinkId: placement.id,
        questionId,
        position: (last._max.position ?? -1) + 1,
        points: input.points,
        description: input.description,
        graderNote: input.graderNote,
        createdById: auth.userId,
      },
      select: itemColumns,
    });
    await tx.rubricItemVersion.create({
      data: {
        itemId: item.id,
        version: 1,
        points: item.points,
        description: item.description,
        graderNote: item.graderNote,
        changedById: auth.userId,
        reason: "created",
      },
    });
    return item;
  });
  const [view] = await itemViews(db, [row]);
  return view!;
}

/** An item of this placement (removed ones too), or 404. */
export async function itemOf(db: Db | Tx, placementId: string, itemId: string): Promise<ItemRow> {
  const item = await db.rubricItem.findUnique({
    where: { id: itemId },
    select: { ...itemColumns, resourceLinkId: true },
  });
  if (!item || item.resourceLinkId !== placementId) throw notFound("No such rubric item in this placement.");
  return item;
}

/** Puts the question's offered items in the order given (which must name each exactly once). */
export async function reorderItems(
  db: Db,
  placement: PlacementRow,
  questionId: string,
  itemIds: readonly string[],
): Promise<void> {
  await db.$transaction(async (tx) => {
    const offered = await tx.rubricItem.findMany({
      where: { resourceLinkId: placement.id, questionId, deletedAt: null },
      select: { id: true },
    });
    const given = new Set(itemIds);
    if (given.size !== itemIds.length || offered.length !== given.size || offered.some((o) => !given.has(o.id)))
      throw badRequest("Name every rubric item of the question exactly once, in the new order.", "incomplete_order");
    for (const [position, id] of itemIds.entries()) await tx.rubricItem.update({ where: { id }, data: { position } });
  });
}

/** Removes an item from what graders are offered; answers that have it keep it and its points. */
export async function deleteItem(db: Db, placement: PlacementRow, itemId: string): Promise<void> {
  const item = await itemOf(db, placement.id, itemId);
  if (item.deletedAt) return;
  await db.rubricItem.update({ where: { id: item.id }, data: { deletedAt: new Date() } });
}

/**
 * Scores each answer with exactly these items, the adjustment and the feedback (a group of answers at once). An
 * item removed from the rubric may stay on an answer that has it, but is applied to no other.
 */
export async function scoreWithItems(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  questionId: string,
  input: RubricScoreInput,
): Promise<QuestionScore[]> {
  const attemptIds = [...new Set(input.attemptIds)].sort();
  const wanted = [...new Set(input.itemIds)];
  return db.$transaction(async (tx) => {
    // Items first, then attempts, in the order an item edit takes them (rubric-rescore.ts), so the two wait for
    // each other instead of deadlocking, and a score never adds up an item's points from before an edit.
    const items = await tx.$queryRaw<(ItemRow & { resourceLinkId: string })[]>`
      SELECT id, "questionId", position, points, description, "graderNote", version, "deletedAt"
      FROM "RubricItem" WHERE "resourceLinkId" = ${placement.id}::uuid AND "questionId" = ${questionId}
      ORDER BY position, "createdAt", id FOR SHARE`;
    const byId = new Map(items.map((i) => [i.id, i]));
    for (const id of wanted) if (!byId.has(id)) throw badRequest(`No rubric item ${id} on question ${questionId}.`);
    for (const id of attemptIds) await lockAttempt(tx, id);
    const maxPoints = await attemptsToScore(db, tx, placement.id, questionId, attemptIds);
    const before = await tx.questionScore.findMany({ where: { attemptId: { in: attemptIds }, questionId } });
    const grades = await tx.rubricItemGrade.findMany({ where: { attemptId: { in: attemptIds }, questionId } });
    const out: QuestionScore[] = [];
    for (const attemptId of attemptIds) {
      const had = new Set(
        appliedItemIds(
          grades.filter((g) => g.attemptId === attemptId),
          before.find((s) => s.attemptId === attemptId)?.criteria ?? [],
        ),
      );
      for (const id of wanted)
        if (byId.get(id)!.deletedAt && !had.has(id))
          throw badRequest(`The rubric item "${byId.get(id)!.description}" was removed; it cannot be applied.`);
      const chosen = items.filter((i) => wanted.includes(i.id));
      await tx.rubricItemGrade.deleteMany({ where: { attemptId, questionId, itemId: { notIn: wanted } } });
      await tx.rubricItemGrade.createMany({
        data: wanted.map((itemId) => ({ attemptId, questionId, itemId, appliedById: auth.userId })),
        skipDuplicates: true,
      });
      const max = maxPoints.get(attemptId)!;
      const answer = await tx.answer.findUnique({
        where: { attemptId_questionId: { attemptId, questionId } },
        select: { version: true },
      });
      await writeScore(
        tx,
        { attemptId, questionId, maxPoints: max },
        {
          status: "graded",
          points: rubricPoints(
            chosen.map((i) => i.points),
            input.adjustment,
            max,
          ),
          source: "staff",
          criteria: itemCriteria(chosen, input.adjustment),
          feedback: input.feedback,
          answerVersion: answer?.version ?? null,
          gradedById: auth.userId,
          adjustment: input.adjustment,
          reviewedById: auth.userId,
        },
        { source: "staff", byUserId: auth.userId, reason: itemsReason(chosen, input.adjustment) },
      );
      await refreshTotal(tx, attemptId);
      const score = (await scoresOf(tx, attemptId)).find((s) => s.questionId === questionId);
      if (!score) throw new Error("score vanished inside its transaction");
      out.push(score);
    }
    // In the order asked for, as the panel lists them.
    return input.attemptIds.filter((id, i, all) => all.indexOf(id) === i).map((id) => out[attemptIds.indexOf(id)]!);
  });
}
