import { describe, expect, it } from "vitest";
import { isTyping, type KeyPress } from "../../lib/dom/shortcut-keys.ts";
import { gradingKey, shortcutList } from "./grading-keys.ts";

const press = (key: string, patch: Partial<KeyPress> = {}): KeyPress => ({
  key,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  target: { tagName: "BODY" },
  ...patch,
});
const task = { kind: "parameter-task", criteria: 10 };
const text = { kind: "text", criteria: 0 };

describe("grading keys", () => {
  it("map n, p and a to next, previous and accept", () => {
    expect([gradingKey(press("n"), task), gradingKey(press("p"), task), gradingKey(press("a"), task)]).toEqual([
      { kind: "next" },
      { kind: "previous" },
      { kind: "accept" },
    ]);
  });

  it("toggle criteria 1-9 with their digit and the tenth with 0, only those the task has", () => {
    expect(gradingKey(press("1"), task)).toEqual({ kind: "toggle", index: 0 });
    expect(gradingKey(press("9"), task)).toEqual({ kind: "toggle", index: 8 });
    expect(gradingKey(press("0"), task)).toEqual({ kind: "toggle", index: 9 });
    expect(gradingKey(press("5"), { kind: "parameter-task", criteria: 4 })).toBeNull();
  });

  it("leave digits to the rubric panel on text questions", () => {
    expect(gradingKey(press("1"), text)).toBeNull();
    expect(gradingKey(press("a"), text)).toEqual({ kind: "accept" });
  });

  it("never fire while typing in a field or with a modifier", () => {
    for (const target of [
      { tagName: "INPUT", type: "text" },
      { tagName: "INPUT", type: "number" },
      { tagName: "TEXTAREA" },
      { tagName: "DIV", isContentEditable: true },
    ])
      expect(gradingKey(press("a", { target }), task)).toBeNull();
    expect(gradingKey(press("n", { ctrlKey: true }), task)).toBeNull();
    expect(gradingKey(press("a", { metaKey: true }), task)).toBeNull();
    expect(gradingKey(press("1", { altKey: true }), task)).toBeNull();
  });

  it("still fire with focus on a checkbox, a radio or a button", () => {
    expect(isTyping({ tagName: "INPUT", type: "checkbox" })).toBe(false);
    expect(isTyping({ tagName: "INPUT", type: "radio" })).toBe(false);
    expect(gradingKey(press("n", { target: { tagName: "BUTTON" } }), task)).toEqual({ kind: "next" });
  });

  it("are listed for the page", () => {
    expect(shortcutList("parameter-task").map((s) => s.keys)).toEqual(["1-9, 0", "a", "n", "p"]);
    expect(shortcutList("single-choice").map((s) => s.keys)).toEqual(["a", "n", "p"]);
  });
});
