// A revision as the slider names it: "v7 of 12, 14:03:22, +2 min" (the clock time of the save, and the time since
// the save before it), and what it changed in a line.
import type { AnswerRevision } from "@volumevisual/quiz-schema";

const clock = new Intl.DateTimeFormat("en-GB", {
  hour: "2-digit",
  minute: "2-digit",
  second: "2-digit",
  hour12: false,
});

/** 12_000 → "+12 s", 125_000 → "+2 min", 3_900_000 → "+1 h 5 min". */
export function formatGap(ms: number): string {
  const s = Math.max(0, Math.round(ms / 1000));
  if (s < 60) return `+${s} s`;
  const min = Math.floor(s / 60);
  if (min < 60) return `+${min} min`;
  const h = Math.floor(min / 60);
  return min % 60 === 0 ? `+${h} h` : `+${h} h ${min % 60} min`;
}

/**
 * "v7 of 12, 14:03:22, +2 min": the 7th of 12 saves (by position: the player's version counter may skip numbers),
 * its clock time, and the time since the save before; the first save says "first save" instead of a gap.
 */
export function revisionLabel(
  revisions: readonly Pick<AnswerRevision, "version" | "savedAt">[],
  index: number,
): string {
  const r = revisions[index];
  if (!r) return "";
  const at = new Date(r.savedAt);
  const prev = revisions[index - 1];
  const gap = prev ? formatGap(at.getTime() - new Date(prev.savedAt).getTime()) : "first save";
  return `v${index + 1} of ${revisions.length}, ${clock.format(at)}, ${gap}`;
}

/** "Diffuse light 0.4 → 0.9; Sampling rate 1 → 2", or a sentence when nothing changed. */
export function changesLine(revision: Pick<AnswerRevision, "changes">, first: boolean): string {
  if (revision.changes.length === 0)
    return first ? "Saved as the question started." : "No change from the save before.";
  return revision.changes.map((c) => `${c.label} ${c.detail}`).join("; ");
}
