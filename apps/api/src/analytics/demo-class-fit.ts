// Fitting a synthetic group's marks to a published mean and standard deviation, for the demo class
// (demo-class-plan.ts): n values, each one of the values the question can really give (a choice question's
// reachable scores, a person's marks in steps of 5, a respondent's mean over k Likert items), whose mean and
// population SD come as close to the target as those values allow. Deterministic: the same input, the same values.

export interface FitTarget {
  n: number;
  mean: number;
  /** Population SD (divides by n), as the paper's tables. */
  sd: number;
}

export interface Moments {
  mean: number;
  sd: number;
}

export function moments(values: readonly number[]): Moments {
  const n = values.length;
  if (n === 0) return { mean: NaN, sd: NaN };
  const mean = values.reduce((s, v) => s + v, 0) / n;
  const variance = values.reduce((s, v) => s + (v - mean) ** 2, 0) / n;
  return { mean, sd: Math.sqrt(variance) };
}

/** Acklam's rational approximation of the standard normal quantile (relative error below 1.2e-9). */
export function normalQuantile(p: number): number {
  const a = [
    -39.69683028665376, 220.9460984245205, -275.9285104469687, 138.357751867269, -30.66479806614716, 2.506628277459239,
  ];
  const b = [-54.47609879822406, 161.5858368580409, -155.6989798598866, 66.80131188771972, -13.28068155288572];
  const c = [
    -0.007784894002430293, -0.3223964580411365, -2.400758277161838, -2.549732539343734, 4.374664141464968,
    2.938163982698783,
  ];
  const d = [0.007784695709041462, 0.3224671290700398, 2.445134137142996, 3.754408661907416];
  const low = 0.02425;
  const poly = (k: number[], x: number) => k.reduce((s, v) => s * x + v, 0);
  if (p < low) {
    const q = Math.sqrt(-2 * Math.log(p));
    return poly(c, q) / (poly(d, q) * q + 1);
  }
  if (p > 1 - low) return -normalQuantile(1 - p);
  const q = p - 0.5;
  const r = q * q;
  return (poly(a, r) * q) / (poly(b, r) * r + 1);
}

/**
 * n values from `allowed` whose mean and population SD are as close to the target as a local search finds: start
 * from the normal quantiles scaled to the target (each snapped to the nearest allowed value), then change one value,
 * or when no single change helps two at once, while that brings the moments closer. Returned highest first.
 */
export function fitValues(target: FitTarget, allowed: readonly number[]): number[] {
  const choices = [...new Set(allowed)].sort((a, b) => a - b);
  const n = target.n;
  if (choices.length === 0 || n <= 0) return [];
  const nearest = (v: number) => choices.reduce((best, c) => (Math.abs(c - v) < Math.abs(best - v) ? c : best));
  const values = Array.from({ length: n }, (_, i) => nearest(target.mean + target.sd * normalQuantile((i + 0.5) / n)));
  // The moments from the sum and the sum of squares, so that a move is scored in constant time.
  let sum = values.reduce((a, v) => a + v, 0);
  let squares = values.reduce((a, v) => a + v * v, 0);
  const error = (s: number, q: number) => {
    const mean = s / n;
    const sd = Math.sqrt(Math.max(0, q / n - mean * mean));
    return (mean - target.mean) ** 2 + (sd - target.sd) ** 2;
  };
  const apply = (i: number, v: number) => {
    sum += v - values[i]!;
    squares += v * v - values[i]! ** 2;
    values[i] = v;
  };
  for (let round = 0; round < 10_000; round++) {
    const current = error(sum, squares);
    let best: { moves: [number, number][]; e: number } = { moves: [], e: current - 1e-12 };
    for (let i = 0; i < n; i++)
      for (const v of choices) {
        const e = error(sum + v - values[i]!, squares + v * v - values[i]! ** 2);
        if (e < best.e) best = { moves: [[i, v]], e };
      }
    if (best.moves.length === 0)
      for (let i = 0; i < n; i++)
        for (let j = i + 1; j < n; j++)
          for (const v of choices)
            for (const w of choices) {
              const s = sum + v - values[i]! + w - values[j]!;
              const q = squares + v * v - values[i]! ** 2 + w * w - values[j]! ** 2;
              const e = error(s, q);
              if (e < best.e)
                best = {
                  moves: [
                    [i, v],
                    [j, w],
                  ],
                  e,
                };
            }
    if (best.moves.length === 0) break;
    for (const [i, v] of best.moves) apply(i, v);
  }
  return values.sort((a, b) => b - a);
}

/** 0, step, 2 step, ... up to max (marks a person gives in steps, e.g. 5 of 100). */
export function steps(max: number, step: number): number[] {
  return Array.from({ length: Math.floor(max / step + 1e-9) + 1 }, (_, i) => Math.round(i * step * 1000) / 1000);
}
