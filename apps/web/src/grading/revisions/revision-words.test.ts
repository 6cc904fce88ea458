import { describe, expect, it } from "vitest";
import { changesLine, formatGap, revisionLabel } from "./revision-words.ts";

describe("revision words", () => {
  it("formats the gap since the save before", () => {
    expect([
      formatGap(12_000),
      formatGap(59_400),
      formatGap(125_000),
      formatGap(3_600_000),
      formatGap(3_900_000),
    ]).toEqual(["+12 s", "+59 s", "+2 min", "+1 h", "+1 h 5 min"]);
  });

  it('names a revision "v7 of 12, 14:03:22, +2 min" in local time', () => {
    const at = (h: number, m: number, s: number) => new Date(2026, 11, 16, h, m, s).toISOString();
    const revisions = [
      { version: 1, savedAt: at(14, 0, 5) },
      { version: 3, savedAt: at(14, 1, 2) },
      { version: 7, savedAt: at(14, 3, 22) },
    ];
    expect(revisions.map((_, i) => revisionLabel(revisions, i))).toEqual([
      "v1 of 3, 14:00:05, first save",
      "v2 of 3, 14:01:02, +57 s",
      "v3 of 3, 14:03:22, +2 min",
    ]);
  });

  it("lists the changes, or says there were none", () => {
    const changes = [
      { setting: "lighting.diffuse", label: "Diffuse light", detail: "0.4 → 0.9" },
      { setting: "samplingRate", label: "Sampling rate", detail: "1 → 2" },
    ];
    expect(changesLine({ changes }, false)).toBe("Diffuse light 0.4 → 0.9; Sampling rate 1 → 2");
    expect(changesLine({ changes: [] }, true)).toBe("Saved as the question started.");
    expect(changesLine({ changes: [] }, false)).toBe("No change from the save before.");
  });
});
