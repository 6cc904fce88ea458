import { QuizSettingsSchema } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { computeDeadline, effectiveSettings } from "./settings.ts";

const quiz = QuizSettingsSchema.parse({ attemptsAllowed: 2, timeLimitMinutes: 60 });
const start = new Date("2030-03-01T10:00:00Z");

describe("effective settings", () => {
  it("takes the quiz's values unless the placement overrides them; null overrides mean none", () => {
    expect(effectiveSettings(quiz, {})).toEqual({
      attemptsAllowed: 2,
      timeLimitMinutes: 60,
      dueAt: null,
      releasePolicy: "hold",
      revealAnswers: "after_due_date",
      anonymousGrading: false,
    });
    expect(
      effectiveSettings(quiz, { attemptsAllowed: null, timeLimitMinutes: 45, dueAt: "2030-03-01T12:30:00+02:00" }),
    ).toEqual({
      attemptsAllowed: null,
      timeLimitMinutes: 45,
      dueAt: "2030-03-01T10:30:00.000Z",
      releasePolicy: "hold",
      revealAnswers: "after_due_date",
      anonymousGrading: false,
    });
    expect(effectiveSettings(quiz, { timeLimitMinutes: null }).timeLimitMinutes).toBeNull();
    expect(effectiveSettings(quiz, { releasePolicy: "auto" }).releasePolicy).toBe("auto");
    expect(effectiveSettings(quiz, { anonymousGrading: true }).anonymousGrading).toBe(true);
  });

  it("reveals answers after the due date unless the placement says otherwise, never where the quiz says so", () => {
    expect(effectiveSettings(quiz, { revealAnswers: "after_last_attempt" }).revealAnswers).toBe("after_last_attempt");
    const secret = QuizSettingsSchema.parse({ revealAnswersAfterRelease: false });
    expect(effectiveSettings(secret, {}).revealAnswers).toBe("never");
    expect(effectiveSettings(secret, { revealAnswers: "after_last_attempt" }).revealAnswers).toBe("never");
  });
});

describe("deadlines", () => {
  const at = (iso: string | null) => (iso === null ? null : new Date(iso));
  it.each([
    // time limit, due date, extra minutes -> deadline
    [60, null, 0, "2030-03-01T11:00:00Z"],
    [60, null, 30, "2030-03-01T11:30:00Z"],
    [60, "2030-03-01T10:45:00Z", 0, "2030-03-01T10:45:00Z"], // capped by the due date
    [60, "2030-03-01T11:10:00Z", 30, "2030-03-01T11:10:00Z"], // extra time is capped too
    [null, "2030-03-01T12:00:00Z", 30, "2030-03-01T12:00:00Z"], // no limit: the due date alone
    [null, null, 30, null], // neither: never
  ])("limit %s, due %s, extra %s -> %s", (limit, due, extra, expected) => {
    const settings = {
      attemptsAllowed: 1,
      timeLimitMinutes: limit,
      dueAt: due,
      releasePolicy: "hold" as const,
      revealAnswers: "after_due_date" as const,
      anonymousGrading: false,
    };
    expect(computeDeadline(start, settings, extra)).toEqual(at(expected));
  });
});
