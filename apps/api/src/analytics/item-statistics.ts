// Item and test statistics of a quiz, by the formulas of Moodle's quiz statistics report
// (question/classes/statistics/questions/calculator.php for each question, mod/quiz/report/statistics for the test),
// written out in docs/statistics.md. Input is every counted attempt's marks, question by question, whoever gave them
// (choice scoring, the grader, a person), so no score is left out. Moodle's standard deviations are sample ones
// (n - 1); the paper's tables use population ones (n), so both are given and every view names the one it shows.

export interface ItemSpec {
  id: string;
  maxMark: number;
}

export interface Summary {
  n: number;
  mean: number;
  median: number;
  min: number;
  max: number;
  /** Sample standard deviation (n - 1), Moodle's; null below two attempts. */
  sdSample: number | null;
  /** Population standard deviation (n), the paper's. */
  sdPopulation: number;
}

export interface ItemStatistics extends Summary {
  id: string;
  maxMark: number;
  /** Mean mark over the maximum, 0..1 (Moodle shows it as a percentage). */
  facility: number | null;
  /** 100 × the correlation of the item's marks with the rest of the test (the item itself left out). */
  discriminationIndex: number | null;
  /**
   * 100 × the item's covariance with the rest of the test over the largest covariance its marks could have (both
   * sorted the same way): how much of the discrimination its facility allows it shows. Moodle flags below 15%.
   */
  discriminativeEfficiency: number | null;
}

export interface TestStatistics {
  total: Summary;
  /** Cronbach's alpha as a percentage (Moodle's coefficient of internal consistency); null where undefined. */
  cic: number | null;
  /** 100 × √(1 − cic/100): the share of the score's spread that is random error. */
  errorRatio: number | null;
  /** errorRatio × the sample standard deviation of the totals / 100, in marks. */
  standardError: number | null;
  items: ItemStatistics[];
}

const sum = (xs: readonly number[]) => xs.reduce((a, b) => a + b, 0);

function median(sorted: readonly number[]): number {
  const m = sorted.length >> 1;
  return sorted.length % 2 ? sorted[m]! : (sorted[m - 1]! + sorted[m]!) / 2;
}

/** n, mean, median, min, max and both standard deviations of `xs` (at least one value). */
export function summary(xs: readonly number[]): Summary {
  const n = xs.length;
  const mean = sum(xs) / n;
  const squares = sum(xs.map((x) => (x - mean) ** 2));
  const sorted = [...xs].sort((a, b) => a - b);
  return {
    n,
    mean,
    median: median(sorted),
    min: sorted[0]!,
    max: sorted[n - 1]!,
    sdSample: n > 1 ? Math.sqrt(squares / (n - 1)) : null,
    sdPopulation: Math.sqrt(squares / n),
  };
}

/** Sample covariance of two equally long series; null below two values. */
function covariance(xs: readonly number[], ys: readonly number[]): number | null {
  const n = xs.length;
  if (n < 2) return null;
  const mx = sum(xs) / n;
  const my = sum(ys) / n;
  let c = 0;
  for (let i = 0; i < n; i++) c += (xs[i]! - mx) * (ys[i]! - my);
  return c / (n - 1);
}

function itemStatistics(item: ItemSpec, marks: readonly number[], totals: readonly number[]): ItemStatistics {
  const s = summary(marks);
  const others = totals.map((t, i) => t - marks[i]!);
  const variance = covariance(marks, marks);
  const otherVariance = covariance(others, others);
  const cov = covariance(marks, others);
  const byValue = (a: number, b: number) => a - b;
  const covMax = covariance([...marks].sort(byValue), [...others].sort(byValue));
  return {
    id: item.id,
    maxMark: item.maxMark,
    ...s,
    facility: item.maxMark > 0 ? s.mean / item.maxMark : null,
    discriminationIndex:
      cov !== null && variance && otherVariance ? (100 * cov) / Math.sqrt(variance * otherVariance) : null,
    discriminativeEfficiency: cov !== null && covMax ? (100 * cov) / covMax : null,
  };
}

/**
 * The statistics of a test from `marks[attempt][item]`, one row per counted attempt in the order of `items`.
 * Cronbach's alpha needs two items, three attempts and totals that differ (as Moodle's report does).
 */
export function testStatistics(items: readonly ItemSpec[], marks: readonly (readonly number[])[]): TestStatistics {
  if (marks.length === 0) throw new Error("no attempts to compute statistics from");
  for (const row of marks)
    if (row.length !== items.length) throw new Error(`an attempt has ${row.length} marks for ${items.length} items`);
  const totals = marks.map(sum);
  const total = summary(totals);
  const stats = items.map((item, j) =>
    itemStatistics(
      item,
      marks.map((row) => row[j]!),
      totals,
    ),
  );
  const k2 = total.sdSample === null ? null : total.sdSample ** 2;
  const p = items.length;
  let cic: number | null = null;
  if (k2 && p > 1 && marks.length > 2) {
    const itemVariances = sum(stats.map((s) => (s.sdSample ?? 0) ** 2));
    cic = ((100 * p) / (p - 1)) * (1 - itemVariances / k2);
  }
  // Alpha can be negative (items that disagree); the error ratio is then undefined, as it is in Moodle's report.
  const errorRatio = cic !== null && cic <= 100 && cic >= 0 ? 100 * Math.sqrt(1 - cic / 100) : null;
  const standardError = errorRatio !== null && total.sdSample !== null ? (errorRatio * total.sdSample) / 100 : null;
  return { total, cic, errorRatio, standardError, items: stats };
}

/**
 * The point-biserial correlation of a choice (chose the option or not) with the total score: positive for an
 * option the stronger students choose, negative for a distractor that draws them. Null where either never varies.
 */
export function pointBiserial(chose: readonly boolean[], totals: readonly number[]): number | null {
  const x = chose.map((c) => (c ? 1 : 0));
  const cov = covariance(x, totals);
  const vx = covariance(x, x);
  const vy = covariance(totals, totals);
  return cov !== null && vx && vy ? cov / Math.sqrt(vx * vy) : null;
}
