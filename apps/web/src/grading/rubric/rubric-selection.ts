// What the rubric panel works out before it saves: which items the answers (one, or a group) have in common,
// toggling one, the points that will result, and an item's versions in words.
import { rubricPoints, type RubricAnswer, type RubricItem, type RubricItemVersion } from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";

/** Items every answer has; a group is saved with one set for all (the API's rubric-scores). */
export function commonItems(answers: readonly Pick<RubricAnswer, "itemIds">[]): string[] {
  const [first, ...rest] = answers;
  if (!first) return [];
  return first.itemIds.filter((id) => rest.every((a) => a.itemIds.includes(id)));
}

/** How many of the answers have the item, where only some do (null when all or none do). */
export function partialCount(answers: readonly Pick<RubricAnswer, "itemIds">[], itemId: string): number | null {
  const n = answers.filter((a) => a.itemIds.includes(itemId)).length;
  return n > 0 && n < answers.length ? n : null;
}

export function toggled(selection: readonly string[], itemId: string): string[] {
  return selection.includes(itemId) ? selection.filter((id) => id !== itemId) : [...selection, itemId];
}

/** The points the answers will get: the selected items' points and the adjustment, within 0 and the maximum. */
export function selectionPoints(
  items: readonly Pick<RubricItem, "id" | "points">[],
  selection: readonly string[],
  adjustment: number,
  maxPoints: number,
): number {
  return rubricPoints(
    items.filter((i) => selection.includes(i.id)).map((i) => i.points),
    adjustment,
    maxPoints,
  );
}

export const signedPoints = (n: number) => (n > 0 ? `+${formatPoints(n)}` : formatPoints(n));

/** "v2, 3 → 2 points, by Tess, too generous"; the first version reads "v1, 3 points, by Tess". */
export function versionWords(v: RubricItemVersion, previous: RubricItemVersion | undefined): string {
  const parts = [`v${v.version}`];
  if (!previous) parts.push(`${signedPoints(v.points)} points`);
  else if (previous.points !== v.points)
    parts.push(`${signedPoints(previous.points)} → ${signedPoints(v.points)} points`);
  if (previous && previous.description !== v.description) parts.push(`reworded from "${previous.description}"`);
  if (previous && previous.graderNote !== v.graderNote) parts.push("note changed");
  if (v.changedBy) parts.push(`by ${v.changedBy.displayName}`);
  if (v.reason && v.reason !== "created") parts.push(v.reason);
  return parts.join(", ");
}

/** A number typed in a field, or null when it is not one (the field then says so; nothing is sent). */
export function parsePoints(text: string): number | null {
  const t = text.trim().replace(",", ".");
  if (!/^[+-]?(\d+(\.\d*)?|\.\d+)$/.test(t)) return null;
  const n = Number(t);
  return Number.isFinite(n) && Math.abs(n) <= 1000 ? n : null;
}
