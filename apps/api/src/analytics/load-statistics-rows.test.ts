// Which attempt of each student counts: first and last by number, best by total with ties to the later attempt and
// an attempt still waiting for a score below any total, all of them.
import { describe, expect, it } from "vitest";
import { chooseAttempts, readCriteria, type SubmittedAttempt } from "./load-statistics-rows.ts";

const a = (userId: string, number: number, score: number | null): SubmittedAttempt => ({
  id: `${userId}${number}`,
  userId,
  number,
  score,
  quizVersionId: "v",
});
// Listed out of order, as a query may return them.
const attempts = [
  a("ann", 2, 80),
  a("bob", 1, 50),
  a("ann", 3, 40),
  a("ann", 1, 60),
  a("bob", 2, 50),
  a("cy", 1, null),
  a("cy", 2, 10),
];
const ids = (choice: Parameters<typeof chooseAttempts>[1]) => chooseAttempts(attempts, choice).map((x) => x.id);

describe("chooseAttempts", () => {
  it("takes the first and the last attempt by number", () => {
    expect(ids("first")).toEqual(["ann1", "bob1", "cy1"]);
    expect(ids("last")).toEqual(["ann3", "bob2", "cy2"]);
  });

  it("takes the best total, the later of a tie, and any total over one still waiting", () => {
    expect(ids("best")).toEqual(["ann2", "bob2", "cy2"]);
    expect(chooseAttempts([a("dee", 1, null), a("dee", 2, null)], "best").map((x) => x.id)).toEqual(["dee2"]);
  });

  it("takes every attempt, by student and number", () => {
    expect(ids("all")).toEqual(["ann1", "ann2", "ann3", "bob1", "bob2", "cy1", "cy2"]);
  });
});

describe("readCriteria", () => {
  it("reads each stored result's id, points, maximum and pending flag, and skips what is not a result", () => {
    const stored = [
      { id: "cutting", label: "Cutting", points: 15, maxPoints: 30, comment: "half", pending: false },
      { id: "manual", label: "By a person", points: 0, maxPoints: 10, comment: "", pending: true },
      { id: "broken", points: "15" },
      null,
    ];
    expect(readCriteria(stored)).toEqual([
      { id: "cutting", points: 15, maxPoints: 30, pending: false },
      { id: "manual", points: 0, maxPoints: 10, pending: true },
    ]);
    expect(readCriteria({ not: "an array" })).toEqual([]);
  });
});
