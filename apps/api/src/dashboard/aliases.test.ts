import { describe, expect, it } from "vitest";
import { gradingOrderKey, studentAlias } from "./aliases.ts";

const users = Array.from({ length: 200 }, (_, i) => `00000000-0000-4000-8000-${String(i).padStart(12, "0")}`);

describe("student aliases", () => {
  it("are stable for a placement and differ between placements", () => {
    expect(studentAlias("salt-a", users[0]!)).toBe(studentAlias("salt-a", users[0]!));
    expect(studentAlias("salt-a", users[0]!)).not.toBe(studentAlias("salt-b", users[0]!));
    expect(studentAlias("salt-a", users[0]!)).toMatch(/^Student [0-9A-HJKMNP-TV-Z]{5}$/);
  });

  it("are distinct across a class of 200", () => {
    expect(new Set(users.map((u) => studentAlias("salt-a", u))).size).toBe(200);
  });
});

describe("the grading order", () => {
  it("is a stable shuffle: not the id order, the same every time, another for another placement", () => {
    const order = (salt: string) =>
      [...users].sort((a, b) => gradingOrderKey(salt, a).localeCompare(gradingOrderKey(salt, b)));
    expect(order("salt-a")).toEqual(order("salt-a"));
    expect(order("salt-a")).not.toEqual(users);
    expect(order("salt-a")).not.toEqual(order("salt-b"));
    // The alias and the order use separate keys, so sorting by alias does not reveal the order.
    const byAlias = [...users].sort((a, b) => studentAlias("salt-a", a).localeCompare(studentAlias("salt-a", b)));
    expect(byAlias).not.toEqual(order("salt-a"));
  });
});
