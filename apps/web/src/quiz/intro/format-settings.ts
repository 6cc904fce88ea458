// Placement settings in words for students and instructors: time limits, due dates with their time zone, attempts,
// and when the answer key is shown.
import type { EffectiveSettings } from "@volumevisual/quiz-schema";

const UTC_NAMES = new Set(["UTC", "Etc/UTC", "Etc/GMT", "GMT", "Etc/Universal", "Etc/Zulu", "Universal", "Zulu"]);

/** A zone's offset from UTC at an instant, in minutes east, read from Intl so any zone (not just the browser's) works. */
function offsetMinutes(at: Date, zone: string): number {
  const name = new Intl.DateTimeFormat("en-US", { timeZone: zone, timeZoneName: "longOffset" })
    .formatToParts(at)
    .find((p) => p.type === "timeZoneName")?.value;
  const m = name?.match(/^GMT([+-−])(\d{2}):(\d{2})$/);
  if (!m) return -at.getTimezoneOffset();
  const minutes = Number(m[2]) * 60 + Number(m[3]);
  return m[1] === "+" ? minutes : -minutes;
}

/**
 * A time zone in words, e.g. "Europe/Berlin, UTC+01:00", or plain "UTC" where the zone is UTC itself (never
 * "UTC (UTC+00:00)"). No parentheses of its own, so callers can put it in theirs without nesting them.
 */
export function timeZoneLabel(
  at: Date = new Date(),
  zone: string = Intl.DateTimeFormat().resolvedOptions().timeZone,
): string {
  const minutes = offsetMinutes(at, zone);
  if (UTC_NAMES.has(zone) && minutes === 0) return "UTC";
  const sign = minutes >= 0 ? "+" : "−";
  const abs = Math.abs(minutes);
  const hh = String(Math.floor(abs / 60)).padStart(2, "0");
  const mm = String(abs % 60).padStart(2, "0");
  return `${zone}, UTC${sign}${hh}:${mm}`;
}

/** "Monday, 2 March 2026, 17:00 (Europe/Berlin, UTC+01:00)": always with the zone, so nobody misreads it. */
export function formatInstant(iso: string, zone: string = Intl.DateTimeFormat().resolvedOptions().timeZone): string {
  const d = new Date(iso);
  const text = d.toLocaleString(undefined, {
    weekday: "long",
    year: "numeric",
    month: "long",
    day: "numeric",
    hour: "2-digit",
    minute: "2-digit",
    timeZone: zone,
  });
  return `${text} (${timeZoneLabel(d, zone)})`;
}

export function formatMinutes(minutes: number): string {
  const h = Math.floor(minutes / 60);
  const m = minutes % 60;
  const parts = [h > 0 ? `${h} hour${h === 1 ? "" : "s"}` : null, m > 0 ? `${m} minute${m === 1 ? "" : "s"}` : null];
  return parts.filter(Boolean).join(" ") || "0 minutes";
}

/** The value a datetime-local input shows for an instant, in the browser's time zone. */
export function toLocalInput(iso: string | null): string {
  if (!iso) return "";
  const d = new Date(iso);
  const two = (n: number) => String(n).padStart(2, "0");
  return `${d.getFullYear()}-${two(d.getMonth() + 1)}-${two(d.getDate())}T${two(d.getHours())}:${two(d.getMinutes())}`;
}

/** The instant a datetime-local input's value means in the browser's time zone (ISO, UTC); null if empty or invalid. */
export function fromLocalInput(value: string): string | null {
  if (!/^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}(:\d{2})?$/.test(value)) return null;
  const d = new Date(value);
  return Number.isNaN(d.getTime()) ? null : d.toISOString();
}

/**
 * When the correct answers show, to the student (`you`) or to staff (`student`); the rule is the server's
 * (apps/api/src/quiz/reveal.ts).
 */
export function revealAnswersText(
  s: Pick<EffectiveSettings, "revealAnswers" | "dueAt">,
  reader: "you" | "student" = "you",
): string {
  if (s.revealAnswers === "never") return "Not shown";
  const scores = reader === "you" ? "your released scores" : "the student's released scores";
  if (s.revealAnswers === "after_due_date" && s.dueAt !== null) return `Shown with ${scores} after the due date`;
  return `Shown with ${scores} once ${reader === "you" ? "you have" : "they have"} no attempt left`;
}
