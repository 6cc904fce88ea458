import { describe, expect, it } from "vitest";
import { formatMs, formatPoints } from "./numbers.ts";

describe("numbers in words", () => {
  it("shows points without trailing zeros", () => {
    expect(formatPoints(20)).toBe("20");
    expect(formatPoints(27.5)).toBe("27.5");
    expect(formatPoints(1 / 3)).toBe("0.33");
    expect(formatPoints(0)).toBe("0");
  });

  it("shows durations in a unit that suits them", () => {
    expect(formatMs(0)).toBe("0 ms");
    expect(formatMs(849.6)).toBe("850 ms");
    expect(formatMs(1234)).toBe("1.2 s");
    expect(formatMs(42_000)).toBe("42 s");
    expect(formatMs(60_000)).toBe("1 min");
    expect(formatMs(61_400)).toBe("1 min 1 s");
  });
});
