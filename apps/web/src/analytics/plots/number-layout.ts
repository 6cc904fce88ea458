// Students' values of one number parameter (the isovalue, a lighting term) against the reference: a histogram of
// the values on the parameter's axis, the reference a line and the rubric's accepted range shaded. An open end of
// the range (null) runs to the axis's edge. The axis spans the values, the reference and the range's ends.
import { scaleLinear } from "d3";

export interface NumberLayout {
  width: number;
  height: number;
  baseY: number;
  top: number;
  bins: { x: number; y: number; width: number; height: number; from: number; to: number; count: number }[];
  referenceX: number | null;
  accepted: { x0: number; x1: number } | null;
  /** Values inside the accepted range (both ends included), or null without a range. */
  inside: number | null;
  xTicks: { x: number; label: string }[];
}

export function numberLayout(
  values: readonly number[],
  reference: number | null,
  accepted: { min: number | null; max: number | null } | null,
  { width = 420, height = 120, left = 12, right = 12, bottom = 24, top = 8, binCount = 24 } = {},
): NumberLayout {
  const ends = [...values, ...(reference === null ? [] : [reference]), accepted?.min, accepted?.max].filter(
    (v): v is number => typeof v === "number" && Number.isFinite(v),
  );
  let lo = ends.length ? Math.min(...ends) : 0;
  let hi = ends.length ? Math.max(...ends) : 1;
  if (hi === lo) {
    lo -= 0.5;
    hi += 0.5;
  }
  const x = scaleLinear()
    .domain([lo, hi])
    .nice()
    .range([left, width - right]);
  const [d0, d1] = x.domain() as [number, number];
  const step = (d1 - d0) / binCount;
  const counts = new Array<number>(binCount).fill(0);
  for (const v of values) counts[Math.min(binCount - 1, Math.max(0, Math.floor((v - d0) / step)))]! += 1;
  const baseY = height - bottom;
  const y = scaleLinear()
    .domain([0, Math.max(1, ...counts)])
    .range([baseY, top]);
  const inside =
    accepted === null
      ? null
      : values.filter(
          (v) => (accepted.min === null || v >= accepted.min) && (accepted.max === null || v <= accepted.max),
        ).length;
  return {
    width,
    height,
    baseY,
    top,
    bins: counts.map((count, i) => {
      const from = d0 + i * step;
      return {
        x: x(from),
        y: y(count),
        width: Math.max(0, x(from + step) - x(from) - 1),
        height: baseY - y(count),
        from,
        to: from + step,
        count,
      };
    }),
    referenceX: reference === null ? null : x(reference),
    accepted: accepted === null ? null : { x0: x(accepted.min ?? d0), x1: x(accepted.max ?? d1) },
    inside,
    xTicks: x.ticks(5).map((v) => ({ x: x(v), label: String(v) })),
  };
}
