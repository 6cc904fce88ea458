// Numbers as staff and students read them: points without trailing zeros, durations in the unit that suits them.

/** 20 → "20", 27.5 → "27.5", 1/3 → "0.33". */
export function formatPoints(n: number): string {
  if (Number.isInteger(n)) return String(n);
  return String(Math.round(n * 100) / 100);
}

/** 850 → "850 ms", 1234 → "1.2 s", 61_000 → "1 min 1 s". */
export function formatMs(ms: number): string {
  if (ms < 1000) return `${Math.round(ms)} ms`;
  if (ms < 60_000) return `${(ms / 1000).toFixed(ms < 10_000 ? 1 : 0)} s`;
  const minutes = Math.floor(ms / 60_000);
  const seconds = Math.round((ms % 60_000) / 1000);
  return seconds === 0 ? `${minutes} min` : `${minutes} min ${seconds} s`;
}
