import { describe, expect, it } from "vitest";
import { parseHexEntry } from "../../components/color-picker/model/hex-entry.ts";
import { parseNumberEntry } from "../../components/transfer-function/model/format.ts";
import { commitEntry } from "./commit-entry.ts";

describe("committing a typed entry", () => {
  const number = (text: string) => parseNumberEntry("Value", text);

  it("commits what the parser accepts, as its value", () => {
    expect(commitEntry("120", "12", number)).toEqual({ commit: 120 });
    expect(commitEntry(" 1e90ff ", "#ff0000", parseHexEntry)).toEqual({ commit: "#1e90ff" });
    expect(commitEntry("#1EF", "#ff0000", parseHexEntry)).toEqual({ commit: "#11eeff" });
  });

  it("changes nothing for the text shown, or for another spelling of it", () => {
    // 12.3004 shown as "12.30": leaving the field untouched must not round the value to 12.3.
    expect(commitEntry("12.30", "12.30", number)).toEqual({ unchanged: true });
    expect(commitEntry(".5", "0.5", number)).toEqual({ unchanged: true });
    expect(commitEntry("#FF0000", "#ff0000", parseHexEntry)).toEqual({ unchanged: true });
  });

  it("refuses what the parser refuses, saying what is wanted", () => {
    expect(commitEntry("", "12", number)).toEqual({ error: "Value: enter a number" });
    expect(commitEntry("12x", "12", number)).toEqual({ error: "Value: enter a number" });
    expect(commitEntry("Infinity", "12", number)).toEqual({ error: "Value: enter a number" });
    expect(commitEntry("#12345", "#ff0000", parseHexEntry)).toEqual({ error: "Use a color like #1e90ff" });
  });
});
