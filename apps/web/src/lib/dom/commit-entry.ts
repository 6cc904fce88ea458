// What committing a typed entry does (CommitField.tsx): an entry left as shown changes nothing (leaving a field
// must not round the value behind it to its display); one the parser refuses is an error and changes nothing; one
// it accepts is committed, unless its canonical text is what the field already shows.

/** A parser's answer: the value with its canonical text, or the message that says what is wanted. */
export type EntryParse<T> = { value: T; text: string } | { error: string };

export type EntryOutcome<T> = { error: string } | { commit: T } | { unchanged: true };

export function commitEntry<T>(draft: string, shown: string, parse: (text: string) => EntryParse<T>): EntryOutcome<T> {
  if (draft.trim() === shown) return { unchanged: true };
  const parsed = parse(draft);
  if ("error" in parsed) return { error: parsed.error };
  return parsed.text === shown ? { unchanged: true } : { commit: parsed.value };
}
