import type { CourseQuizDraft, QuizDraftContent } from "@volumevisual/quiz-schema";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { HttpError } from "../../lib/http/http-error.ts";
import { memoryDraftBackup } from "./draft-backup.ts";
import { createDraftStore, DEBOUNCE_MS, type DraftApi } from "./draft-store.ts";

const T0 = "2026-12-17T05:00:00.000Z";

const quiz = (ids: string[]) => ({
  schemaVersion: 1,
  id: "mine",
  title: "Mine",
  questions: ids.map((id) => ({ kind: "text", id, prompt: `Prompt ${id}`, points: 1, maxLength: 100 })),
});

const reply = (draft: QuizDraftContent, at: string): CourseQuizDraft => ({
  id: "mine",
  title: typeof draft["title"] === "string" ? draft["title"] : "",
  draft,
  issues: [],
  draftUpdatedAt: at,
  published: null,
  unpublishedChanges: true,
});

/** A server that keeps one draft with optimistic concurrency, as the authoring route does. */
function fakeServer(initial = quiz(["q1", "q2", "q3"])) {
  const state = { draft: structuredClone(initial) as QuizDraftContent, at: T0, n: 0 };
  const puts: { draft: QuizDraftContent; base: string }[] = [];
  let failNext: Error | null = null;
  let hold: Promise<void> | null = null;
  const api: DraftApi = {
    fetchDraft: () => Promise.resolve(reply(structuredClone(state.draft), state.at)),
    saveDraft: async (_id, draft, base) => {
      puts.push({ draft: structuredClone(draft), base });
      if (hold) await hold;
      if (failNext) {
        const err = failNext;
        failNext = null;
        throw err;
      }
      if (base !== state.at) throw new HttpError(409, "changed elsewhere", "stale_draft");
      state.draft = structuredClone(draft);
      state.at = new Date(Date.parse(T0) + ++state.n * 1000).toISOString();
      return reply(structuredClone(state.draft), state.at);
    },
    isStale: (err) => err instanceof HttpError && err.status === 409,
  };
  return {
    state,
    puts,
    api,
    failOnce: (err: Error) => void (failNext = err),
    holdSaves: () => {
      let release!: () => void;
      hold = new Promise((r) => (release = r));
      return () => {
        hold = null;
        release();
      };
    },
    /** Another tab saves. */
    saveElsewhere: (draft: QuizDraftContent) => {
      state.draft = structuredClone(draft);
      state.at = new Date(Date.parse(T0) + ++state.n * 1000).toISOString();
    },
  };
}

const ids = (s: { draft: { questions: { id: string }[] } }) => s.draft.questions.map((q) => q.id);

async function ready(server = fakeServer(), backup = memoryDraftBackup()) {
  const store = createDraftStore({ quizId: "mine", api: server.api, backup, now: () => 42 });
  await store.getState().load();
  return { store, server, backup };
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe("question list edits", () => {
  it("moves a question and the open question follows it", async () => {
    const { store } = await ready();
    store.getState().select(0);
    store.getState().moveQuestion(0, 2);
    expect(ids(store.getState())).toEqual(["q2", "q3", "q1"]);
    expect(store.getState().selected).toBe(2);
    // The open question is not the moved one: it keeps its question, at its new index.
    store.getState().select(1); // q3
    store.getState().moveQuestion(2, 0); // q1 to the top
    expect(ids(store.getState())).toEqual(["q1", "q2", "q3"]);
    expect(store.getState().selected).toBe(2);
    expect(store.getState().draft.questions[store.getState().selected]!.id).toBe("q3");
  });

  it("ignores a move past either end", async () => {
    const { store } = await ready();
    store.getState().moveQuestion(0, -1);
    store.getState().moveQuestion(2, 3);
    expect(ids(store.getState())).toEqual(["q1", "q2", "q3"]);
    expect(store.getState().revision).toBe(0);
  });

  it("adds a question of each kind with a free id, and every one passes QuizSchema", async () => {
    const { store } = await ready(fakeServer(quiz(["q1", "q3"])));
    for (const kind of ["single-choice", "multiple-choice", "text", "parameter-task"] as const)
      store.getState().addQuestion(kind);
    expect(ids(store.getState())).toEqual(["q1", "q3", "q2", "q4", "q5", "q6"]);
    expect(store.getState().selected).toBe(5);
    const { QuizSchema } = await import("@volumevisual/quiz-schema");
    expect(QuizSchema.safeParse(store.getState().draft).error?.issues ?? []).toEqual([]);
  });

  it("duplicates a question under it with a fresh id", async () => {
    const { store } = await ready();
    store.getState().duplicateQuestion(1);
    expect(ids(store.getState())).toEqual(["q1", "q2", "q2-copy", "q3"]);
    store.getState().duplicateQuestion(1);
    expect(ids(store.getState())).toEqual(["q1", "q2", "q2-copy2", "q2-copy", "q3"]);
    expect(store.getState().selected).toBe(2);
  });

  it("removes a question and puts it back where it was on undo", async () => {
    const { store } = await ready();
    store.getState().select(2);
    store.getState().removeQuestion(1);
    expect(ids(store.getState())).toEqual(["q1", "q3"]);
    expect(store.getState().selected).toBe(1);
    expect(store.getState().removed?.question.id).toBe("q2");
    store.getState().undoRemove();
    expect(ids(store.getState())).toEqual(["q1", "q2", "q3"]);
    expect(store.getState().selected).toBe(1);
    expect(store.getState().removed).toBeNull();
  });
});

describe("autosave", () => {
  it("sends one PUT once editing pauses for the debounce, with the newest draft", async () => {
    const { store, server } = await ready();
    store.getState().setQuiz({ title: "M" });
    vi.advanceTimersByTime(DEBOUNCE_MS - 100);
    store.getState().setQuiz({ title: "Mi" });
    vi.advanceTimersByTime(DEBOUNCE_MS - 100);
    store.getState().setQuiz({ title: "Min" });
    expect(server.puts).toHaveLength(0);
    expect(store.getState().save.kind).toBe("pending");
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(server.puts).toHaveLength(1);
    expect(server.puts[0]!.draft["title"]).toBe("Min");
    expect(server.puts[0]!.base).toBe(T0);
    expect(store.getState().save).toEqual({ kind: "saved", at: 42 });
    expect(store.getState().baseUpdatedAt).toBe("2026-12-17T05:00:01.000Z");
  });

  it("sends an edit made during a save after it, on the new base", async () => {
    const { store, server } = await ready();
    const release = server.holdSaves();
    store.getState().setQuiz({ title: "A" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(store.getState().save.kind).toBe("saving");
    store.getState().setQuiz({ title: "AB" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(server.puts).toHaveLength(1);
    release();
    await vi.advanceTimersByTimeAsync(0);
    expect(store.getState().save.kind).toBe("pending");
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(server.puts.map((p) => [p.draft["title"], p.base])).toEqual([
      ["A", T0],
      ["AB", "2026-12-17T05:00:01.000Z"],
    ]);
    expect(server.state.draft["title"]).toBe("AB");
    expect(store.getState().save.kind).toBe("saved");
  });

  it("keeps a failed edit, says why, and sends it on retry", async () => {
    const { store, server, backup } = await ready();
    server.failOnce(new HttpError(503, "The database is busy."));
    store.getState().setQuiz({ title: "Kept" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(store.getState().save).toEqual({ kind: "failed", message: "The database is busy." });
    expect(store.getState().draft.title).toBe("Kept");
    expect(backup.data?.draft["title"]).toBe("Kept");
    await store.getState().flush();
    expect(server.state.draft["title"]).toBe("Kept");
    expect(store.getState().save.kind).toBe("saved");
    expect(backup.data).toBeNull();
  });

  it("stops on a 409 from another tab's save, then overwrites or reloads as the author chooses", async () => {
    const { store, server } = await ready();
    server.saveElsewhere(quiz(["other"]));
    store.getState().setQuiz({ title: "Mine, edited" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(store.getState().save.kind).toBe("conflict");
    // Further edits are kept but not sent until the author chooses.
    store.getState().setQuiz({ title: "Mine, edited twice" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS * 3);
    expect(server.puts).toHaveLength(1);
    expect(store.getState().save.kind).toBe("conflict");

    await store.getState().overwrite();
    expect(server.state.draft["title"]).toBe("Mine, edited twice");
    expect(store.getState().save.kind).toBe("saved");

    server.saveElsewhere(quiz(["other"]));
    store.getState().setQuiz({ title: "Lost on purpose" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(store.getState().save.kind).toBe("conflict");
    await store.getState().reload();
    expect(ids(store.getState())).toEqual(["other"]);
    expect(store.getState().save).toEqual({ kind: "saved", at: null });
  });
});

describe("unsaved-edit recovery", () => {
  it("puts back and saves the edits a closed tab left in its backup", async () => {
    const first = await ready();
    first.server.failOnce(new TypeError("Failed to fetch"));
    first.store.getState().removeQuestion(0);
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(first.store.getState().save.kind).toBe("failed");
    first.store.getState().dispose();

    // The page is loaded again in the same tab: the server still has three questions.
    expect(ids({ draft: first.server.state.draft as never })).toEqual(["q1", "q2", "q3"]);
    const again = await ready(first.server, first.backup);
    expect(again.store.getState().restored).toBe(true);
    expect(ids(again.store.getState())).toEqual(["q2", "q3"]);
    expect(ids({ draft: first.server.state.draft as never })).toEqual(["q2", "q3"]);
    expect(again.store.getState().save.kind).toBe("saved");
    expect(first.backup.data).toBeNull();
  });

  it("asks before a backup overwrites a draft saved elsewhere since", async () => {
    const server = fakeServer();
    const backup = memoryDraftBackup({ draft: quiz(["mine-only"]), baseUpdatedAt: T0 });
    server.saveElsewhere(quiz(["theirs"]));
    const { store } = await ready(server, backup);
    expect(ids(store.getState())).toEqual(["mine-only"]);
    expect(store.getState().save.kind).toBe("conflict");
    expect(ids({ draft: server.state.draft as never })).toEqual(["theirs"]);
  });

  it("drops a backup that equals the server's draft", async () => {
    const server = fakeServer();
    const backup = memoryDraftBackup({ draft: quiz(["q1", "q2", "q3"]), baseUpdatedAt: "2020-01-01T00:00:00.000Z" });
    const { store } = await ready(server, backup);
    expect(store.getState().restored).toBe(false);
    expect(backup.data).toBeNull();
    expect(server.puts).toHaveLength(0);
  });
});
