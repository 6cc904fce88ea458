// Moving through one question's queue (the placement's stable random order, apps/api dashboard/queue.ts): "next"
// and "previous" go to the neighbouring answer that the filter shows, skipping the others; with "needs review only"
// a reviewed answer is passed over, except the one on screen, which stays where it is so that accepting it does
// not make the page jump. At the end, "next" wraps to the first answer still shown, so skipped ones come back.
import type { QueueItem } from "@volumevisual/quiz-schema";

export type QueueFilter = "needs-review" | "all";

const shown = (item: QueueItem, filter: QueueFilter) => filter === "all" || !item.reviewed;

/** The answer after (or before) `currentId` that the filter shows; null when there is none other. */
export function neighbour(
  items: readonly QueueItem[],
  currentId: string | null,
  filter: QueueFilter,
  direction: 1 | -1,
): string | null {
  const n = items.length;
  if (n === 0) return null;
  const at = currentId === null ? -1 : items.findIndex((i) => i.attemptId === currentId);
  const start = at === -1 ? (direction === 1 ? -1 : n) : at;
  for (let step = 1; step <= n; step++) {
    const i = start + direction * step;
    if (i < 0 || i >= n) {
      // Wrap only forwards: "previous" at the first answer stays there.
      if (direction === -1) return null;
      const j = ((i % n) + n) % n;
      const item = items[j]!;
      if (item.attemptId !== currentId && shown(item, filter)) return item.attemptId;
      continue;
    }
    const item = items[i]!;
    if (shown(item, filter)) return item.attemptId;
  }
  return null;
}

/** Where the page starts: the answer in the address if it is in the queue, else the first one the filter shows. */
export function startingAnswer(items: readonly QueueItem[], wanted: string | null, filter: QueueFilter): string | null {
  if (wanted && items.some((i) => i.attemptId === wanted)) return wanted;
  return items.find((i) => shown(i, filter))?.attemptId ?? null;
}

/** "3 of 200 reviewed". */
export const progressText = (p: { reviewed: number; total: number }) => `${p.reviewed} of ${p.total} reviewed`;
