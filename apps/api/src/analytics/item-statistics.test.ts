// Expected values were computed independently with NumPy (np.std with ddof 0 and 1, np.cov, np.corrcoef, and
// Moodle's sorted pairing for the largest covariance), not with this module.
import { describe, expect, it } from "vitest";
import { SIX_ATTEMPT_ITEMS, SIX_ATTEMPT_MARKS } from "./fixtures/six-attempts.ts";
import { pointBiserial, summary, testStatistics } from "./item-statistics.ts";

describe("the paper's Table 3, Q2 for the VolVis-familiar group", () => {
  it("is 70.00 ± 45.83 with the population standard deviation (seven of ten scored 100, three 0)", () => {
    const s = summary([100, 100, 0, 100, 100, 0, 100, 100, 0, 100]);
    expect(s.mean.toFixed(2)).toBe("70.00");
    expect(s.sdPopulation.toFixed(2)).toBe("45.83");
    // Moodle's sample standard deviation of the same class is another number: the views must say which.
    expect(s.sdSample!.toFixed(2)).toBe("48.30");
    expect([s.n, s.median, s.min, s.max]).toEqual([10, 100, 0, 100]);
  });
});

describe("a six-attempt, three-item fixture", () => {
  const items = [...SIX_ATTEMPT_ITEMS];
  const marks = SIX_ATTEMPT_MARKS;
  const t = testStatistics(items, marks);
  const six = (x: number | null) => (x === null ? null : Number(x.toFixed(6)));

  it("gives each item's facility, standard deviations and median", () => {
    expect(t.items.map((i) => [i.id, six(i.facility), six(i.sdSample), six(i.sdPopulation), i.median])).toEqual([
      ["a", 0.666667, 0.516398, 0.471405, 1],
      ["b", 0.5, 0.547723, 0.5, 0.5],
      ["c", 0.583333, 0.752773, 0.687184, 1],
    ]);
  });

  it("gives the discrimination index against the rest of the test and the discriminative efficiency", () => {
    expect(t.items.map((i) => [six(i.discriminationIndex), six(i.discriminativeEfficiency)])).toEqual([
      [50, 57.142857],
      [15.617376, 20],
      [64.705882, 64.705882],
    ]);
  });

  it("gives the totals, Cronbach's alpha, the error ratio and the standard error", () => {
    expect([t.total.mean, t.total.median].map(six)).toEqual([2.333333, 2.5]);
    expect([six(t.total.sdSample), six(t.total.sdPopulation)]).toEqual([1.36626, 1.247219]);
    expect([six(t.cic), six(t.errorRatio), six(t.standardError)]).toEqual([58.928571, 64.086994, 0.875595]);
  });

  it("correlates an option with the total (point-biserial)", () => {
    const totals = marks.map((r) => r[0]! + r[1]! + r[2]!);
    expect(six(pointBiserial([true, true, false, false, true, true], totals))).toBe(0.755929);
    // An option everyone chose says nothing.
    expect(pointBiserial(Array(6).fill(true), totals)).toBeNull();
  });

  it("leaves out what is undefined instead of dividing by zero", () => {
    const same = testStatistics(items, [
      [1, 1, 2],
      [1, 1, 2],
      [1, 1, 2],
    ]);
    expect([same.cic, same.errorRatio, same.items[0]!.discriminationIndex]).toEqual([null, null, null]);
    expect(testStatistics(items, [[1, 0, 2]]).total.sdSample).toBeNull();
    expect(() => testStatistics(items, [[1, 0]])).toThrow(/2 marks for 3 items/);
  });
});
