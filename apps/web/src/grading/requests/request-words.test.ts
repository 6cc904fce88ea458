import { describe, expect, it } from "vitest";
import { charactersLeft, outcomeWords } from "./request-words.ts";

describe("regrade request words", () => {
  it("says how the score came out once resolved", () => {
    expect(outcomeWords({ status: "resolved", oldPoints: 40, newPoints: 55 })).toBe(
      "Score changed from 40 to 55 points",
    );
    expect(outcomeWords({ status: "resolved", oldPoints: 40, newPoints: 40 })).toBe("Score unchanged (40 points)");
    expect(outcomeWords({ status: "resolved", oldPoints: null, newPoints: 12.5 })).toBe("Score set to 12.5 points");
    expect(outcomeWords({ status: "open", oldPoints: 40, newPoints: null })).toBe("");
  });

  it("counts characters left only near the limit", () => {
    expect(charactersLeft("x".repeat(100), 2000)).toBe("");
    expect(charactersLeft("x".repeat(1990), 2000)).toBe("10 characters left");
    expect(charactersLeft("x".repeat(2003), 2000)).toBe("3 characters too many");
  });
});
