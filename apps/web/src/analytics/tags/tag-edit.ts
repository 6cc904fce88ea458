// Editing one student's staff tags: what the "Add" field's text does to the current list, checked with the same
// schema the server applies (StudentTagInputSchema), so a bad tag is refused here with the server's words and the
// typed text stays in the field.
import { StudentTagInputSchema } from "@volumevisual/quiz-schema";

export type TagEdit = { ok: true; tags: string[] } | { ok: false; message: string };

/** `text` may hold several tags separated by commas; a tag the student has already is not added twice. */
export function addTags(current: readonly string[], text: string): TagEdit {
  const added = text
    .split(",")
    .map((t) => t.trim())
    .filter((t) => t !== "");
  if (added.length === 0) return { ok: false, message: "Type a tag first, e.g. VolVis-familiar." };
  const tags = [...current];
  for (const t of added) if (!tags.includes(t)) tags.push(t);
  return check(tags);
}

export function removeTag(current: readonly string[], tag: string): TagEdit {
  return check(current.filter((t) => t !== tag));
}

function check(tags: string[]): TagEdit {
  const parsed = StudentTagInputSchema.safeParse({ tags });
  if (parsed.success) return { ok: true, tags: parsed.data.tags };
  const issue = parsed.error.issues[0];
  if (issue?.code === "too_big" && issue.path.length === 1)
    return { ok: false, message: "A student can have at most 20 tags." };
  if (issue?.code === "too_big") return { ok: false, message: "A tag is at most 40 characters." };
  return { ok: false, message: "A tag is plain text: letters, digits, spaces and punctuation, no control characters." };
}

/** Every tag in use, with how many students have it, most used first, for the suggestions and the summary. */
export function tagCounts(students: readonly { tags: readonly string[] }[]): { tag: string; count: number }[] {
  const counts = new Map<string, number>();
  for (const s of students) for (const t of s.tags) counts.set(t, (counts.get(t) ?? 0) + 1);
  return [...counts]
    .map(([tag, count]) => ({ tag, count }))
    .sort((a, b) => b.count - a.count || a.tag.localeCompare(b.tag));
}
