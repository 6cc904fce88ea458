import { describe, expect, it } from "vitest";
import type { KeyPress } from "../../lib/dom/shortcut-keys.ts";
import { itemIndexForKey, itemKey } from "./rubric-keys.ts";

const press = (key: string, more: Partial<KeyPress> = {}): KeyPress => ({
  key,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  target: { tagName: "BODY" },
  ...more,
});

describe("rubric panel keys", () => {
  it("maps 1-9 to the first nine items and 0 to the tenth", () => {
    const keys = ["1", "2", "3", "4", "5", "6", "7", "8", "9", "0"];
    expect(keys.map((k) => itemIndexForKey(press(k), 12, true))).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect([0, 8, 9, 10].map(itemKey)).toEqual(["1", "9", "0", null]);
  });

  it("ignores a digit past the items there are", () => {
    expect([itemIndexForKey(press("3"), 2, true), itemIndexForKey(press("0"), 9, true)]).toEqual([null, null]);
    expect(itemIndexForKey(press("2"), 2, true)).toBe(1);
  });

  it("takes no key while the panel is not active, with a modifier, or when it is not a digit", () => {
    expect(itemIndexForKey(press("1"), 3, false)).toBeNull();
    expect(itemIndexForKey(press("1", { ctrlKey: true }), 3, true)).toBeNull();
    expect(itemIndexForKey(press("1", { metaKey: true }), 3, true)).toBeNull();
    expect(itemIndexForKey(press("1", { altKey: true }), 3, true)).toBeNull();
    expect(["a", "n", "Enter", "F1", "11"].map((k) => itemIndexForKey(press(k), 3, true))).toEqual([
      null,
      null,
      null,
      null,
      null,
    ]);
  });

  it("leaves digits typed in fields to the field, but takes them on buttons and checkboxes", () => {
    const typed = [
      { tagName: "INPUT", type: "text" },
      { tagName: "INPUT", type: "number" },
      { tagName: "input", type: "" },
      { tagName: "TEXTAREA" },
      { tagName: "SELECT" },
      { tagName: "DIV", isContentEditable: true },
    ];
    expect(typed.map((target) => itemIndexForKey(press("1", { target }), 3, true))).toEqual([
      null,
      null,
      null,
      null,
      null,
      null,
    ]);
    const notTyped = [{ tagName: "BUTTON" }, { tagName: "INPUT", type: "checkbox" }, null];
    expect(notTyped.map((target) => itemIndexForKey(press("2", { target }), 3, true))).toEqual([1, 1, 1]);
  });
});
