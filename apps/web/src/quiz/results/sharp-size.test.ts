import { RENDER_MAX_PIXELS } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { sharpSize } from "./sharp-size.ts";

describe("sharpSize", () => {
  it("asks for the pixels the page shows, in steps of 32, and a reference at least as large", () => {
    expect(sharpSize(445, 1)).toEqual({ render: 448, reference: 512, display: 445 });
    expect(sharpSize(200, 1)).toEqual({ render: 224, reference: 256, display: 200 });
    expect(sharpSize(200, 1.5)).toEqual({ render: 320, reference: 512, display: 200 });
  });

  it("shows the picture at its own size where the budget gives fewer pixels than the place has", () => {
    // A 900-pixel column on a 2x screen wants 1800 pixels; the budget is 512 x 512, shown at 256 CSS pixels.
    expect(sharpSize(900, 2)).toEqual({ render: 512, reference: 512, display: 256 });
    expect(sharpSize(900, 1)).toEqual({ render: 512, reference: 512, display: 512 });
    expect(512 * 512).toBe(RENDER_MAX_PIXELS);
  });

  it("never stretches: the image has at least as many pixels as it covers, at every width and ratio", () => {
    for (const ratio of [1, 1.25, 1.5, 2, 3])
      for (let width = 1; width <= 1400; width += 7) {
        const s = sharpSize(width, ratio);
        expect(s.render, `${width} at ${ratio}`).toBeGreaterThanOrEqual(s.display * ratio);
        expect(s.reference).toBeGreaterThanOrEqual(s.render);
        expect(s.display).toBeLessThanOrEqual(Math.max(1, width));
        expect(s.render * s.render).toBeLessThanOrEqual(RENDER_MAX_PIXELS);
      }
  });

  it("takes a missing or broken pixel ratio as 1", () => {
    expect(sharpSize(300, 0)).toEqual(sharpSize(300, 1));
    expect(sharpSize(300, Number.NaN)).toEqual(sharpSize(300, 1));
  });
});
