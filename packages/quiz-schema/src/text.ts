// Text that people type and the server stores. Postgres keeps neither a NUL (U+0000) nor an unpaired UTF-16
// surrogate in text or jsonb, and neither is anything a person meant to type, so every free-text field refuses them
// with a message instead of failing where it is saved.
import type { z } from "zod";

const NUL = "\u0000";
/** A surrogate code unit without its pair: in a `u` regex, a lone surrogate is a code point of its own. */
const LONE_SURROGATE = /\p{Cs}/u;

export const UNSTORABLE_MESSAGE = "contains a character that cannot be stored (a NUL or an unpaired surrogate)";

/** Whether the string holds a NUL or an unpaired surrogate. */
export const hasUnstorableCharacter = (s: string): boolean => s.includes(NUL) || LONE_SURROGATE.test(s);

/** The string with each NUL and unpaired surrogate replaced by U+FFFD (for text nobody can be asked to fix). */
export const replaceUnstorable = (s: string): string =>
  hasUnstorableCharacter(s) ? s.replaceAll(NUL, "\uFFFD").replace(/\p{Cs}/gu, "\uFFFD") : s;

/** A string schema that refuses NULs and unpaired surrogates. */
export const storableText = <S extends z.ZodType<string>>(schema: S) =>
  schema.refine((s) => !hasUnstorableCharacter(s), UNSTORABLE_MESSAGE);

/** The longest display name: the development sign-in refuses longer ones; names from an LMS are cut to it. */
export const DISPLAY_NAME_MAX = 80;

/** At most `max` code points of `s`, never half of a surrogate pair. */
export function truncateText(s: string, max: number): string {
  if (s.length <= max) return s;
  return Array.from(s).slice(0, max).join("");
}
