// Numbers on the statistics page: two decimals like the paper's tables, a dash where a figure does not exist
// (nobody answered, or every mark was the same).

export const NONE = "—";

/** 70 → "70.00", null → "—". */
export function fixed2(n: number | null | undefined): string {
  return n === null || n === undefined || !Number.isFinite(n) ? NONE : n.toFixed(2);
}

/** A fraction 0-1 as a percent with two decimals: 0.625 → "62.50%". */
export function percentOf(fraction: number | null | undefined): string {
  return fraction === null || fraction === undefined || !Number.isFinite(fraction)
    ? NONE
    : `${(fraction * 100).toFixed(2)}%`;
}

/** `points` of `max` in percent of it (the paper's tables score every question out of 100); null when max is 0. */
export function toPercent(points: number | null, max: number): number | null {
  return points === null || !(max > 0) ? null : (points / max) * 100;
}

/** "1 student", "2 students". */
export function count(n: number, one: string, many = `${one}s`): string {
  return `${n} ${n === 1 ? one : many}`;
}
