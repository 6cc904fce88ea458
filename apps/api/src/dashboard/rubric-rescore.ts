// Editing a rubric item (rubric-items.ts): the preview of every answer that has it, old to new points, and the edit
// itself, which adds a RubricItemVersion and re-scores those answers with the item's new points and description in
// one transaction, each with a ScoreChange (also when only the wording changes: the reason then records what the
// student had read, so released feedback is never rewritten without a record). The edit names the version its
// preview was made for and is refused with 409 when the item changed since.
import {
  rubricPoints,
  type RescorePreview,
  type RescoreRow,
  type RubricItemChange,
  type RubricItemEdit,
  type RubricItemEditResult,
} from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { badRequest, conflict } from "../http/errors.ts";
import type { PlacementRow } from "../quiz/access.ts";
import { lockAttempt, refreshTotal, writeScore, type Tx } from "../quiz/grading.ts";
import {
  appliedItemIds,
  itemColumns,
  itemCriteria,
  itemOf,
  itemsReason,
  itemViews,
  type ItemRow,
} from "./rubric-items.ts";

interface Planned {
  row: RescoreRow;
  questionId: string;
  maxPoints: number;
  adjustment: number;
  feedback: string;
  answerVersion: number | null;
  items: ItemRow[];
}

const signed = (n: number) => (n >= 0 ? `+${n}` : `${n}`);

/** Every answer that has the item, scored again with `next` in its place. */
async function plan(db: Db | Tx, item: ItemRow, next: ItemRow): Promise<Planned[]> {
  const grades = await db.rubricItemGrade.findMany({ where: { itemId: item.id }, select: { attemptId: true } });
  const attemptIds = grades.map((g) => g.attemptId);
  const [scores, allGrades, attempts] = await Promise.all([
    db.questionScore.findMany({ where: { attemptId: { in: attemptIds }, questionId: item.questionId } }),
    db.rubricItemGrade.findMany({
      where: { attemptId: { in: attemptIds }, questionId: item.questionId },
      include: {
        item: {
          select: itemColumns,
        },
      },
    }),
    db.attempt.findMany({
      where: { id: { in: attemptIds } },
      select: { id: true, number: true, releasedAt: true, user: { select: { id: true, displayName: true } } },
    }),
  ]);
  const planned: Planned[] = [];
  for (const a of attempts) {
    const score = scores.find((s) => s.attemptId === a.id);
    if (!score) continue;
    const mine = allGrades.filter((g) => g.attemptId === a.id);
    const applied = new Set(appliedItemIds(mine, score.criteria));
    if (!applied.has(item.id)) continue;
    const items = mine
      .filter((g) => applied.has(g.itemId))
      .map((g) => (g.itemId === item.id ? next : g.item))
      .sort((x, y) => x.position - y.position || x.id.localeCompare(y.id));
    planned.push({
      row: {
        attemptId: a.id,
        attemptNumber: a.number,
        student: a.user,
        oldPoints: score.points,
        newPoints: rubricPoints(
          items.map((i) => i.points),
          score.adjustment,
          score.maxPoints,
        ),
        released: a.releasedAt !== null || score.releasedAt !== null,
      },
      questionId: item.questionId,
      maxPoints: score.maxPoints,
      adjustment: score.adjustment,
      feedback: score.feedback,
      answerVersion: score.answerVersion,
      items,
    });
  }
  return planned.sort(
    (x, y) =>
      x.row.student.displayName.localeCompare(y.row.student.displayName) ||
      x.row.attemptNumber - y.row.attemptNumber ||
      x.row.attemptId.localeCompare(y.row.attemptId),
  );
}

const changed = (item: ItemRow, change: RubricItemChange): ItemRow => ({
  ...item,
  points: change.points ?? item.points,
  description: change.description ?? item.description,
  graderNote: change.graderNote ?? item.graderNote,
});

/** Who would change, old to new points, if the item had these points and this description; nothing is written. */
export async function previewRescore(
  db: Db,
  placement: PlacementRow,
  itemId: string,
  change: RubricItemChange,
): Promise<RescorePreview> {
  const item = await itemOf(db, placement.id, itemId);
  const rows = (await plan(db, item, changed(item, change))).map((p) => p.row);
  return {
    itemId: item.id,
    expectedVersion: item.version,
    answers: rows,
    changes: rows.filter((r) => r.oldPoints !== r.newPoints).length,
  };
}

/** Why a re-scored answer changed, with what its student had read when the score was released. */
function rescoreReason(item: ItemRow, next: ItemRow, why: string, p: Planned): string {
  const what =
    item.points !== next.points
      ? `rubric item "${next.description}" v${item.version} -> v${next.version}: ${signed(item.points)} -> ${signed(next.points)} points`
      : `rubric item v${item.version} -> v${next.version} reworded`;
  const seen =
    p.row.released && (item.description !== next.description || item.points !== next.points)
      ? `; the student had seen ${signed(item.points)} "${item.description}"`
      : "";
  return `${what}${why ? ` (${why})` : ""}${seen}; now ${itemsReason(p.items, p.adjustment)}`;
}

export async function editItem(
  db: Db,
  auth: Auth,
  placement: PlacementRow,
  itemId: string,
  edit: RubricItemEdit,
): Promise<RubricItemEditResult> {
  await itemOf(db, placement.id, itemId);
  return db.$transaction(async (tx) => {
    // NO KEY UPDATE: scoring takes the question's items FOR SHARE before its attempts (rubric-items.ts), so it
    // waits for this edit and adds up the new points, and neither waits on the other holding what it needs.
    const [item] = await tx.$queryRaw<ItemRow[]>`
      SELECT id, "questionId", position, points, description, "graderNote", version, "deletedAt"
      FROM "RubricItem" WHERE id = ${itemId}::uuid FOR NO KEY UPDATE`;
    if (!item) throw conflict("This rubric item no longer exists.", "item_gone");
    if (item.version !== edit.expectedVersion)
      throw conflict(
        `This rubric item changed since your preview (it is at version ${item.version}, the preview was of version ${edit.expectedVersion}). Look at the new preview and apply again.`,
        "stale_version",
      );
    if (item.deletedAt) throw conflict("This rubric item was removed; it cannot be edited.", "item_removed");
    const next = { ...changed(item, edit), version: item.version + 1 };
    if (next.points === item.points && next.description === item.description && next.graderNote === item.graderNote)
      throw badRequest("Nothing to change: the points, description and note are as they are.", "no_change");
    await tx.rubricItemVersion.create({
      data: {
        itemId: item.id,
        version: next.version,
        points: next.points,
        description: next.description,
        graderNote: next.graderNote,
        changedById: auth.userId,
        reason: edit.reason,
      },
    });
    const updated = await tx.rubricItem.update({
      where: { id: item.id },
      data: {
        points: next.points,
        description: next.description,
        graderNote: next.graderNote,
        version: next.version,
      },
      select: itemColumns,
    });
    // A note is for graders only: the students' scores do not change with it.
    const rescores = next.points === item.points && next.description === item.description;
    const grades = rescores
      ? []
      : await tx.rubricItemGrade.findMany({ where: { itemId }, select: { attemptId: true } });
    for (const id of [...new Set(grades.map((g) => g.attemptId))].sort()) await lockAttempt(tx, id);
    const planned = rescores ? [] : await plan(tx, item, next);
    for (const p of planned) {
      const key = { attemptId: p.row.attemptId, questionId: p.questionId, maxPoints: p.maxPoints };
      const note = {
        source: "staff" as const,
        byUserId: auth.userId,
        reason: rescoreReason(item, next, edit.reason, p),
      };
      await writeScore(
        tx,
        key,
        {
          status: "graded",
          points: p.row.newPoints,
          source: "staff",
          criteria: itemCriteria(p.items, p.adjustment),
          feedback: p.feedback,
          answerVersion: p.answerVersion,
          gradedById: auth.userId,
        },
        note,
      );
      // writeScore records changes of points; a new wording is a change the student may have read, so it is
      // recorded too (the total stays, so it is not refreshed).
      if (p.row.oldPoints === p.row.newPoints) {
        await tx.scoreChange.create({
          data: {
            attemptId: key.attemptId,
            questionId: key.questionId,
            source: "staff",
            byUserId: auth.userId,
            oldStatus: "graded",
            newStatus: "graded",
            oldPoints: p.row.oldPoints,
            newPoints: p.row.newPoints,
            reason: note.reason.slice(0, 2000),
          },
        });
      } else await refreshTotal(tx, p.row.attemptId);
    }
    const [view] = await itemViews(tx, [updated]);
    return { item: view!, rescored: planned.map((p) => p.row) };
  });
}
