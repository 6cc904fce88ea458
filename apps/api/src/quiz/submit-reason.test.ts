import { describe, expect, it } from "vitest";
import { DEADLINE_SUBMIT_TOLERANCE_MS, submitReasonFor } from "./submit.ts";

describe("submitReasonFor", () => {
  const deadline = new Date("2026-01-01T10:00:00Z");
  const at = (ms: number) => new Date(deadline.getTime() + ms);
  it("is the student's before the deadline, and the deadline's at or just before it", () => {
    expect(submitReasonFor(false, deadline, at(-60_000))).toBe("student");
    expect(submitReasonFor(false, deadline, at(-DEADLINE_SUBMIT_TOLERANCE_MS - 1))).toBe("student");
    expect(submitReasonFor(false, deadline, at(-DEADLINE_SUBMIT_TOLERANCE_MS))).toBe("deadline");
    expect(submitReasonFor(false, deadline, at(3000))).toBe("deadline");
  });
  it("is the student's without a deadline, and staff's whenever staff close it", () => {
    expect(submitReasonFor(false, null, at(0))).toBe("student");
    expect(submitReasonFor(true, deadline, at(3000))).toBe("staff");
  });
});
