// A placement's due date in a list: "due 4 Mar 2027, 17:30" in the reader's locale and zone, or "no due date".
export function formatDue(dueAt: string | null): string {
  if (!dueAt) return "no due date";
  return `due ${new Date(dueAt).toLocaleString(undefined, { dateStyle: "medium", timeStyle: "short" })}`;
}
