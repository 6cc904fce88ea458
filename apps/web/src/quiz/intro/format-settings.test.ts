import { describe, expect, it } from "vitest";
import {
  formatInstant,
  formatMinutes,
  fromLocalInput,
  revealAnswersText,
  timeZoneLabel,
  toLocalInput,
} from "./format-settings.ts";

describe("settings in words", () => {
  it("round-trips a due date through the datetime-local input in this time zone", () => {
    const iso = "2026-03-02T16:00:00.000Z";
    expect(fromLocalInput(toLocalInput(iso))).toBe(iso);
    expect(fromLocalInput("")).toBeNull();
    expect(fromLocalInput("tomorrow")).toBeNull();
  });

  it("names the time zone with its offset, and UTC once", () => {
    const winter = new Date("2026-01-01T00:00:00Z");
    expect(timeZoneLabel(winter, "Europe/Berlin")).toBe("Europe/Berlin, UTC+01:00");
    expect(timeZoneLabel(new Date("2026-07-01T00:00:00Z"), "Europe/Berlin")).toBe("Europe/Berlin, UTC+02:00");
    expect(timeZoneLabel(winter, "America/St_Johns")).toBe("America/St_Johns, UTC−03:30");
    expect(timeZoneLabel(winter, "UTC")).toBe("UTC");
    expect(timeZoneLabel(winter, "Etc/UTC")).toBe("UTC");
    expect(timeZoneLabel(winter, "Europe/London")).toBe("Europe/London, UTC+00:00");
  });

  it("writes an instant with its zone in one pair of parentheses", () => {
    const iso = "2026-03-02T16:00:00.000Z";
    const utc = formatInstant(iso, "UTC");
    expect(utc).toMatch(/ \(UTC\)$/);
    expect(utc).not.toContain("(UTC (");
    const berlin = formatInstant(iso, "Europe/Berlin");
    expect(berlin).toMatch(/(17|05):00( PM)? \(Europe\/Berlin, UTC\+01:00\)$/);
    expect(berlin.match(/\(/g)).toHaveLength(1);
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
