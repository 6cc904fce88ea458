// The due date field of the place-a-quiz form: an <input type="datetime-local"> holds a wall-clock time with no
// zone, which means the browser's own; the API wants an instant.

/** The instant a datetime-local value names in this browser's time zone; undefined for empty, null when invalid. */
export function dueInstant(local: string): string | undefined | null {
  if (local.trim() === "") return undefined;
  if (!/^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}(:\d{2}(\.\d{1,3})?)?$/.test(local)) return null;
  const d = new Date(local);
  return Number.isNaN(d.getTime()) ? null : d.toISOString();
}

/** A datetime-local value for `date` in this browser's time zone (minutes, as the field shows them). */
export function localInputValue(date: Date): string {
  const pad = (n: number) => String(n).padStart(2, "0");
  return `${date.getFullYear()}-${pad(date.getMonth() + 1)}-${pad(date.getDate())}T${pad(date.getHours())}:${pad(date.getMinutes())}`;
}
