import { describe, expect, it } from "vitest";
import { comparisonQuery, parseComparison } from "./compare-query.ts";

describe("parseComparison", () => {
  it("reads two version numbers, or a version and the draft", () => {
    expect(parseComparison("?from=1&to=3")).toEqual({ from: 1, to: 3 });
    expect(parseComparison("?from=2&to=draft")).toEqual({ from: 2, to: "draft" });
    expect(comparisonQuery({ from: 2, to: "draft" })).toBe("from=2&to=draft");
  });

  it("compares nothing for missing, equal or malformed numbers", () => {
    expect(
      ["", "?from=1", "?from=2&to=2", "?from=0&to=1", "?from=1.5&to=2", "?from=a&to=2", "?from=1&to=-2"].map(
        parseComparison,
      ),
    ).toEqual([null, null, null, null, null, null, null]);
  });
});
