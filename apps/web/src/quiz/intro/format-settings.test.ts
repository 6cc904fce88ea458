import { describe, expect, it } from "vitest";
import { formatMinutes, fromLocalInput, revealAnswersText, timeZoneLabel, toLocalInput } from "./format-settings.ts";

describe("settings in words", () => {
  it("round-trips a due date through the datetime-local input in this time zone", () => {
    const iso = "2026-03-02T16:00:00.000Z";
    expect(fromLocalInput(toLocalInput(iso))).toBe(iso);
    expect(fromLocalInput("")).toBeNull();
    expect(fromLocalInput("tomorrow")).toBeNull();
  });

  it("names the time zone with its offset", () => {
    expect(timeZoneLabel(new Date("2026-01-01T00:00:00Z"))).toMatch(/\(UTC[+−]\d\d:\d\d\)$/);
  });

  it("says durations in hours and minutes", () => {
    expect(formatMinutes(90)).toBe("1 hour 30 minutes");
    expect(formatMinutes(1)).toBe("1 minute");
    expect(formatMinutes(120)).toBe("2 hours");
  });

  it("says when the correct answers show", () => {
    const due = "2026-03-02T16:00:00.000Z";
    expect(revealAnswersText({ revealAnswers: "never", dueAt: due })).toBe("Not shown");
    expect(revealAnswersText({ revealAnswers: "after_due_date", dueAt: due })).toMatch(/after the due date$/);
    expect(revealAnswersText({ revealAnswers: "after_due_date", dueAt: null })).toMatch(/no attempt left$/);
    expect(revealAnswersText({ revealAnswers: "after_last_attempt", dueAt: due })).toBe(
      "Shown with your released scores once you have no attempt left",
    );
    expect(revealAnswersText({ revealAnswers: "after_last_attempt", dueAt: due }, "student")).toBe(
      "Shown with the student's released scores once they have no attempt left",
    );
  });
});
