import { describe, expect, it } from "vitest";
import { toLocalInput } from "../quiz/intro/format-settings.ts";
import { dueInstant } from "./due-input.ts";

describe("dueInstant", () => {
  it("reads the field's wall-clock time in the browser's zone", () => {
    const local = "2027-03-04T17:30";
    expect(dueInstant(local)).toBe(new Date(2027, 2, 4, 17, 30).toISOString());
    expect(toLocalInput(dueInstant(local)!)).toBe(local);
  });

  it("is undefined for an empty field and null for one that is no date", () => {
    expect(dueInstant("")).toBeUndefined();
    expect(dueInstant("  ")).toBeUndefined();
    expect(dueInstant("tomorrow")).toBeNull();
    expect(dueInstant("2027-13-40T25:00")).toBeNull();
  });
});
