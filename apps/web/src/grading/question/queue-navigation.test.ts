import type { QueueItem } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { neighbour, progressText, startingAnswer } from "./queue-navigation.ts";

const item = (id: string, reviewed: boolean): QueueItem => ({
  attemptId: id,
  attemptNumber: 1,
  student: { label: id, alias: id, name: null },
  status: "graded",
  points: 10,
  maxPoints: 10,
  source: "grader",
  reviewed,
  groupId: null,
});
// a, c and e still need review; b and d are reviewed.
const items = [item("a", false), item("b", true), item("c", false), item("d", true), item("e", false)];

describe("moving through the queue", () => {
  it("goes to the next answer that needs review, passing reviewed ones", () => {
    expect(neighbour(items, "a", "needs-review", 1)).toBe("c");
    expect(neighbour(items, "c", "needs-review", 1)).toBe("e");
    expect(neighbour(items, "e", "needs-review", -1)).toBe("c");
  });

  it("visits every answer with the filter off", () => {
    expect(neighbour(items, "a", "all", 1)).toBe("b");
    expect(neighbour(items, "b", "all", -1)).toBe("a");
  });

  it("moves on from a reviewed answer on screen (just accepted) to the next one that needs review", () => {
    expect(neighbour(items, "b", "needs-review", 1)).toBe("c");
    expect(neighbour(items, "d", "needs-review", -1)).toBe("c");
  });

  it("wraps forwards to skipped answers, never backwards", () => {
    expect(neighbour(items, "e", "needs-review", 1)).toBe("a");
    expect(neighbour(items, "a", "needs-review", -1)).toBeNull();
  });

  it("has nowhere to go when nothing else needs review", () => {
    const one = [item("a", true), item("b", false), item("c", true)];
    expect(neighbour(one, "b", "needs-review", 1)).toBeNull();
    expect(neighbour([], null, "all", 1)).toBeNull();
  });

  it("starts at the answer in the address, else the first one the filter shows", () => {
    expect(startingAnswer(items, "d", "needs-review")).toBe("d");
    expect(startingAnswer(items, "zzz", "needs-review")).toBe("a");
    expect(startingAnswer([item("a", true), item("b", false)], null, "needs-review")).toBe("b");
    expect(startingAnswer([item("a", true)], null, "needs-review")).toBeNull();
    expect(startingAnswer([item("a", true)], null, "all")).toBe("a");
  });

  it("says the progress", () => {
    expect(progressText({ reviewed: 3, total: 200 })).toBe("3 of 200 reviewed");
  });
});
