// What every criterion kind's form gets: its criterion as drafted, a change handler that replaces it, and the
// settings its "take from ..." buttons read (each parsed, or null where there is none or it does not parse yet).
import type { RenderParams } from "@volumevisual/quiz-schema";
import type { CriterionKind, DraftCriterionOf } from "../criterion-kinds.ts";

export interface CriterionFormProps<K extends CriterionKind> {
  criterion: DraftCriterionOf<K>;
  onChange: (next: DraftCriterionOf<K>) => void;
  reference: RenderParams | null;
  /** The study workspace's settings as the author left them. */
  current: RenderParams | null;
}

/** `c` with `key` set, or removed when `value` is undefined (an open bound is absent, not undefined, in the draft). */
export function withOptional<T extends object, K extends keyof T>(c: T, key: K, value: T[K] | undefined): T {
  const next = { ...c };
  if (value === undefined) delete next[key];
  else next[key] = value;
  return next;
}
