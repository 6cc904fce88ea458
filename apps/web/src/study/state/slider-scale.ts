// How a slider's position maps to a value. Linear for most; logarithmic where the useful values span orders of
// magnitude (shininess 1-256, sampling rate 0.1-16), so that the default sits mid-track and small values stay
// reachable by keyboard; centred-logarithmic for the view's scale (0.05-20), whose useful values sit close to 1.

export interface SliderScale {
  min: number;
  max: number;
  /** The range input's own step (in positions). */
  step: number;
  toPosition(value: number): number;
  toValue(position: number): number;
}

export function linearScale(min: number, max: number, step: number): SliderScale {
  return {
    min,
    max,
    step,
    toPosition: (v) => Math.min(max, Math.max(min, v)),
    toValue: (p) => {
      const snapped = Math.round((p - min) / step) * step + min;
      // Rounded to the step's decimals so that 0.1 + 0.2 shows and stores as 0.3.
      const decimals = Math.max(0, -Math.floor(Math.log10(step)) + 1);
      return Math.min(max, Math.max(min, Number(snapped.toFixed(decimals))));
    },
  };
}

/** Positions 0..steps over log(min)..log(max); values snap to `significant` digits. */
export function logScale(min: number, max: number, steps = 200, significant = 3): SliderScale {
  const a = Math.log(min);
  const b = Math.log(max);
  return {
    min: 0,
    max: steps,
    step: 1,
    toPosition: (v) => (Math.log(Math.min(max, Math.max(min, v))) - a) / ((b - a) / steps),
    toValue: (p) => {
      const v = Math.exp(a + (Math.min(steps, Math.max(0, p)) * (b - a)) / steps);
      return Math.min(max, Math.max(min, Number(v.toPrecision(significant))));
    },
  };
}

/**
 * Logarithmic about the geometric middle of [min, max] (1 for the view's scale, 0.05-20): the middle of the track is
 * that value, and positions the same distance either side of it give reciprocal values (2x one way, 0.5x the
 * other). Plain log over 400x puts 6x at 80% of the track; here log(value) grows as (u + u^3) / 2 of the way to an
 * end (u in -1..1 from the middle), so the track near 1 is twice as fine, 80% is about 3.4x and the ends still reach
 * min and max.
 */
export function centredLogScale(min: number, max: number, steps = 300, significant = 3): SliderScale {
  const centre = Math.log(Math.sqrt(min * max));
  const half = Math.log(max) - centre;
  const halfSteps = steps / 2;
  // t = (u + u^3) / 2 solved for u (one real root; Cardano for u^3 + u - 2t = 0).
  const uOf = (t: number) => {
    const d = Math.sqrt(t * t + 1 / 27);
    return Math.cbrt(t + d) + Math.cbrt(t - d);
  };
  return {
    min: 0,
    max: steps,
    step: 1,
    toPosition: (v) => {
      const t = (Math.log(Math.min(max, Math.max(min, v))) - centre) / half;
      return halfSteps + uOf(Math.max(-1, Math.min(1, t))) * halfSteps;
    },
    toValue: (p) => {
      const u = (Math.min(steps, Math.max(0, p)) - halfSteps) / halfSteps;
      const v = Math.exp(centre + ((u + u ** 3) / 2) * half);
      return Math.min(max, Math.max(min, Number(v.toPrecision(significant))));
    },
  };
}
