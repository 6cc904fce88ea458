// The attempt's timer: the server decides the deadline and enforces it; the player shows the
// time left on the server's clock. The client's clock may be minutes off, so the player measures the offset from
// each reply's `serverTime`, taken as the server's clock at the middle of the request (Cristian's algorithm):
// serverNow ≈ Date.now() + offset.

/** How far the server's clock is ahead of this one, in ms, from a reply's serverTime. */
export function clockOffset(serverTime: string, sentAt: number, receivedAt: number): number {
  return Date.parse(serverTime) - (sentAt + receivedAt) / 2;
}

/** Milliseconds until the deadline on the server's clock; null without a deadline. */
export function remainingMs(deadlineAt: string | null, offsetMs: number, now = Date.now()): number | null {
  if (deadlineAt === null) return null;
  return Date.parse(deadlineAt) - (now + offsetMs);
}

/** "1:05:09", "12:30", "0:07": hours only when there are any; rounds up, so 0:00 means the time is up. */
export function formatRemaining(ms: number): string {
  const total = Math.max(0, Math.ceil(ms / 1000));
  const h = Math.floor(total / 3600);
  const m = Math.floor((total % 3600) / 60);
  const s = total % 60;
  const two = (n: number) => String(n).padStart(2, "0");
  return h > 0 ? `${h}:${two(m)}:${two(s)}` : `${m}:${two(s)}`;
}

/** The same in words, for screen readers: "12 minutes 30 seconds left". */
export function describeRemaining(ms: number): string {
  const total = Math.max(0, Math.ceil(ms / 1000));
  const h = Math.floor(total / 3600);
  const m = Math.floor((total % 3600) / 60);
  const s = total % 60;
  const part = (n: number, unit: string) => (n === 0 ? null : `${n} ${unit}${n === 1 ? "" : "s"}`);
  const words = [part(h, "hour"), part(m, "minute"), h > 0 ? null : part(s, "second")].filter(Boolean);
  return words.length === 0 ? "time is up" : `${words.join(" ")} left`;
}

/**
 * Thresholds at which the timer is announced to screen readers (not every second): 30, 10, 5 and 1 minute left,
 * and 30 seconds. Returns the threshold just crossed between two readings, or null.
 */
export const ANNOUNCE_AT_MS = [30 * 60_000, 10 * 60_000, 5 * 60_000, 60_000, 30_000] as const;

export function crossedThreshold(previousMs: number | null, currentMs: number): number | null {
  if (previousMs === null) return null;
  for (const t of ANNOUNCE_AT_MS) if (previousMs > t && currentMs <= t) return t;
  return null;
}

/** The timer's look: calm, then a warning in the last five minutes, urgent in the last minute. */
export function urgency(ms: number): "normal" | "warning" | "urgent" {
  return ms <= 60_000 ? "urgent" : ms <= 5 * 60_000 ? "warning" : "normal";
}
