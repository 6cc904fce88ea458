// CSV cells: RFC 4180 quoting, and the guard that keeps a spreadsheet from running a cell as a formula.
import { describe, expect, it } from "vitest";
import { csvCell, csvLine } from "./exports.ts";

describe("csvCell", () => {
  it("guards every text that starts a formula with an apostrophe", () => {
    expect(["=1+1", "+1", "-1", "@SUM(A1)", "\tx", "\rx"].map(csvCell)).toEqual([
      "'=1+1",
      "'+1",
      "'-1",
      "'@SUM(A1)",
      "'\tx",
      `"'\rx"`,
    ]);
    expect(csvCell("a=b")).toBe("a=b");
  });

  it("quotes cells with a comma, quote or line break and doubles their quotes", () => {
    expect(csvCell('say "hi", then\nleave')).toBe('"say ""hi"", then\nleave"');
    expect(csvCell('=HYPERLINK("x")')).toBe(`"'=HYPERLINK(""x"")"`);
    expect(csvCell("plain text")).toBe("plain text");
  });

  it("writes numbers as numbers (negative ones unguarded) and null as empty", () => {
    expect([csvCell(-2.5), csvCell(0), csvCell(null), csvCell(Number.NaN)]).toEqual(["-2.5", "0", "", ""]);
    expect(csvLine(["a", 1, null])).toBe("a,1,\r\n");
  });
});
