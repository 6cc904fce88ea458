import { describe, expect, it } from "vitest";
import { addTags, removeTag, tagCounts } from "./tag-edit.ts";

describe("editing a student's staff tags", () => {
  it("adds comma-separated tags, trimmed, without doubles", () => {
    expect(addTags(["VolVis-familiar"], " section A , VolVis-familiar,,")).toEqual({
      ok: true,
      tags: ["VolVis-familiar", "section A"],
    });
  });

  it("refuses empty input, a tag over 40 characters, control characters and a 21st tag", () => {
    expect(addTags([], " , ")).toEqual({ ok: false, message: "Type a tag first, e.g. VolVis-familiar." });
    expect(addTags([], "x".repeat(41))).toEqual({ ok: false, message: "A tag is at most 40 characters." });
    expect(addTags([], "bad\u0007tag")).toEqual({
      ok: false,
      message: "A tag is plain text: letters, digits, spaces and punctuation, no control characters.",
    });
    const twenty = Array.from({ length: 20 }, (_, i) => `t${i}`);
    expect(addTags(twenty, "one more")).toEqual({ ok: false, message: "A student can have at most 20 tags." });
    expect(addTags(twenty, "t3")).toEqual({ ok: true, tags: twenty });
  });

  it("removes exactly the tag asked", () => {
    expect(removeTag(["a", "ab", "b"], "a")).toEqual({ ok: true, tags: ["ab", "b"] });
  });

  it("counts the tags in use, most used first", () => {
    expect(tagCounts([{ tags: ["b", "a"] }, { tags: ["a"] }, { tags: [] }])).toEqual([
      { tag: "a", count: 2 },
      { tag: "b", count: 1 },
    ]);
  });
});
