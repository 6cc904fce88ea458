// CSV quoting (RFC 4180), number printing, and the apostrophe that keeps a spreadsheet from running user text as a
// formula. That each table matches the JSON cell by cell is routes/statistics.int.test.ts's.
import { describe, expect, it } from "vitest";
import { csv, text } from "./statistics-csv.ts";

describe("csv", () => {
  it("quotes fields with commas, quotes and line breaks, and ends lines with CRLF", () => {
    expect(
      csv(
        ["a", "b"],
        [
          ["x,y", 'say "hi"'],
          ["two\nlines", "plain"],
        ],
      ),
    ).toBe('a,b\r\n"x,y","say ""hi"""\r\n"two\nlines",plain\r\n');
  });

  it("prints numbers to 4 decimals without trailing zeros, and nothing for a missing figure", () => {
    expect(csv(["n"], [[45.825756949558], [70], [-0.0000001], [null], [true], [0.1 + 0.2]])).toBe(
      "n\r\n45.8258\r\n70\r\n0\r\n\r\ntrue\r\n0.3\r\n",
    );
  });

  it("puts an apostrophe before text a spreadsheet would run as a formula", () => {
    expect(["=SUM(A1)", "+1", "-2", "@cmd", "\tx", "plain", "a=b"].map(text)).toEqual([
      "'=SUM(A1)",
      "'+1",
      "'-2",
      "'@cmd",
      "'\tx",
      "plain",
      "a=b",
    ]);
    // Numbers are not text: a negative discrimination stays a number.
    expect(csv(["d"], [[-12.5]])).toBe("d\r\n-12.5\r\n");
  });
});
