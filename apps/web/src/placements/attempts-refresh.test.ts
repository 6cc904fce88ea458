import { describe, expect, it } from "vitest";
import { HttpError } from "../quiz/api/quiz-api.ts";
import { attemptsRefresher, type RefreshNotice } from "./attempts-refresh.ts";

function deferred<T>() {
  let resolve!: (v: T) => void;
  let reject!: (e: unknown) => void;
  const promise = new Promise<T>((res, rej) => {
    resolve = res;
    reject = rej;
  });
  return { promise, resolve, reject };
}

describe("refreshing the attempts list", () => {
  it("turns a failed refresh into a notice, never a rejection, and keeps what the list showed", async () => {
    const shown: string[] = [];
    const notices: (RefreshNotice | null)[] = [];
    let next: () => Promise<string> = () => Promise.reject(new HttpError(500, "Something went wrong on our side."));
    const refresh = attemptsRefresher(
      () => next(),
      (d) => shown.push(d),
      (n) => notices.push(n),
    );
    await expect(refresh()).resolves.toBeUndefined();
    expect(shown).toEqual([]);
    expect(notices).toEqual([
      {
        message:
          "The attempts could not be refreshed (Something went wrong on our side.); the list may be out of date.",
      },
    ]);
    // Trying again works once the server answers, and the notice goes.
    next = () => Promise.resolve("13 scores");
    await refresh();
    expect(shown).toEqual(["13 scores"]);
    expect(notices.at(-1)).toBeNull();
  });

  it("says to sign in again when the session has expired", async () => {
    const notices: (RefreshNotice | null)[] = [];
    const refresh = attemptsRefresher(
      () => Promise.reject(new HttpError(401, "Sign in first.")),
      () => undefined,
      (n) => notices.push(n),
    );
    await refresh();
    expect(notices[0]?.message).toMatch(/sign in again/);
  });

  it("shows only the newest refresh's answer when refreshes overlap", async () => {
    const first = deferred<string>();
    const second = deferred<string>();
    const answers = [first, second];
    const shown: string[] = [];
    const notices: (RefreshNotice | null)[] = [];
    const refresh = attemptsRefresher(
      () => answers.shift()!.promise,
      (d) => shown.push(d),
      (n) => notices.push(n),
    );
    const a = refresh();
    const b = refresh();
    second.resolve("after the 13th score");
    first.reject(new HttpError(500, "late failure"));
    await Promise.all([a, b]);
    expect(shown).toEqual(["after the 13th score"]);
    expect(notices).toEqual([null]);
  });
});
