// The due date field of the place-a-quiz form: an <input type="datetime-local"> holds a wall-clock time with no
// zone, which means the browser's own; the API wants an instant. The conversion is the settings form's
// (quiz/intro/format-settings.ts); this adds only that an empty field means no due date.
import { fromLocalInput } from "../quiz/intro/format-settings.ts";

/** The instant a datetime-local value names in this browser's time zone; undefined for empty, null when invalid. */
export function dueInstant(local: string): string | undefined | null {
  return local.trim() === "" ? undefined : fromLocalInput(local);
}
