import { describe, expect, it } from "vitest";
import { RenderParamsSchema } from "@volumevisual/quiz-schema";
import { VIEW_SCALE as scale } from "../controls/view-scale.ts";
import { LIMITS } from "./params-edits.ts";
const at = (fraction: number) => scale.toValue(scale.min + fraction * (scale.max - scale.min));

describe("the scale slider", () => {
  it("spans exactly the range RenderParams allows", () => {
    const shape = RenderParamsSchema.shape.view.shape.scale;
    expect(shape.minValue).toBe(0.05);
    expect(shape.maxValue).toBe(20);
    expect([LIMITS.scale[0], LIMITS.scale[1]]).toEqual([0.05, 20]);
    expect(at(0)).toBe(0.05);
    expect(at(1)).toBe(20);
  });

  it("has 1 in the middle and reciprocal values either side", () => {
    expect(at(0.5)).toBe(1);
    expect(scale.toPosition(1)).toBe(150);
    for (const f of [0.1, 0.25, 0.4]) expect(at(0.5 + f) * at(0.5 - f)).toBeCloseTo(1, 2);
  });

  it("keeps 80% of the track near 3.4x, not 6x (plain log over 0.05-20 gives 6.03x there)", () => {
    expect(at(0.8)).toBe(3.39);
    expect(at(0.2)).toBe(0.295);
    expect(at(0.6)).toBe(1.37);
    expect(at(0.9)).toBe(7.14);
  });

  it("round-trips values to within one step of the track", () => {
    for (const v of [0.05, 0.1, 0.5, 1, 1.4, 1.63, 3, 7.5, 20]) {
      const back = scale.toValue(Math.round(scale.toPosition(v)));
      expect(Math.abs(Math.log(back / v)), String(v)).toBeLessThan(0.045);
    }
  });
});
