// Free text the server stores: a NUL or a lone surrogate is refused with a message that says so (Postgres would
// refuse it later as a server error), while every real character, astral ones included, passes.
import { describe, expect, it } from "vitest";
import { AccommodationInputSchema } from "./api/placement.ts";
import { DevSignInRequestSchema } from "./api/session.ts";
import { SaveAnswerRequestSchema } from "./quiz/answer.ts";
import { hasUnstorableCharacter, truncateText, UNSTORABLE_MESSAGE } from "./text.ts";

const textAnswer = (text: string) => SaveAnswerRequestSchema.safeParse({ version: 1, value: { kind: "text", text } });

describe("unstorable characters", () => {
  it.each([
    ["a NUL", "before\u0000after"],
    ["a lone high surrogate", "bad \ud83d end"],
    ["a lone low surrogate", "\ude00"],
    ["a pair in the wrong order", "\ude00\ud83d"],
  ])("refuses %s in a text answer, a name and a note", (_what, text) => {
    const answer = textAnswer(text);
    expect(answer.success).toBe(false);
    expect(answer.error?.issues[0]?.message).toBe(UNSTORABLE_MESSAGE);
    expect(DevSignInRequestSchema.safeParse({ name: `Ada ${text}`, role: "student" }).success).toBe(false);
    expect(AccommodationInputSchema.safeParse({ note: text }).success).toBe(false);
  });

  it("accepts every real character, astral ones included", () => {
    for (const text of ["Grüße, 世界 😀 ‍👩‍🔬", "tab\tand\nnewline", ""]) {
      expect(hasUnstorableCharacter(text)).toBe(false);
      expect(textAnswer(text).success).toBe(true);
    }
    expect(DevSignInRequestSchema.safeParse({ name: "Zoë 😀", role: "ta" }).success).toBe(true);
  });

  it("caps names at 80 characters in the development sign-in", () => {
    expect(DevSignInRequestSchema.safeParse({ name: "a".repeat(80), role: "student" }).success).toBe(true);
    expect(DevSignInRequestSchema.safeParse({ name: "a".repeat(81), role: "student" }).success).toBe(false);
  });

  it("truncates without splitting a surrogate pair", () => {
    expect(truncateText("ab😀cd", 3)).toBe("ab😀");
    expect(hasUnstorableCharacter(truncateText("😀".repeat(100), 80))).toBe(false);
  });
});
