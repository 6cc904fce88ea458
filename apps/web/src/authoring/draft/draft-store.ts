// The quiz editor's state: the draft as the author edits it (a QuizInput that need not be valid yet), which
// question is open, and how saving goes. Every edit is saved by itself: a PUT of the whole draft once editing
// pauses for DEBOUNCE_MS, one PUT at a time, each naming the draftUpdatedAt it was made on so that the server
// refuses (409) a save over a draft another tab or window saved since; the author then chooses between that
// version (reload) and this one (overwrite). Until the server has an edit it is kept in memory and in this tab's
// sessionStorage (draft-backup.ts), and a failed save keeps it and says so with a retry; the next load of the
// editor puts a backed-up draft back and saves it.
import type {
  CourseQuizDraft,
  DraftIssue,
  PublishedVersion,
  QuestionInput,
  QuestionKind,
  QuizDraftContent,
  QuizInput,
} from "@volumevisual/quiz-schema";
import { createStore, type StoreApi } from "zustand/vanilla";
import { deepEqual } from "../../lib/equal/deep-equal.ts";
import type { DraftBackup } from "./draft-backup.ts";
import { copyId, freeId, newQuestion } from "./starters.ts";

export const DEBOUNCE_MS = 800;

export type SaveState =
  | { kind: "saved"; at: number | null }
  /** Edited; the save goes once editing pauses. */
  | { kind: "pending" }
  | { kind: "saving" }
  /** The last save failed (network, server): the edits are kept; a retry or the next edit sends them again. */
  | { kind: "failed"; message: string }
  /** Another tab or window saved this draft after this one loaded it; nothing is sent until the author chooses. */
  | { kind: "conflict" };

export interface RemovedQuestion {
  question: QuestionInput;
  index: number;
}

export interface DraftState {
  status: "loading" | "ready" | "error";
  loadError: string | null;
  title: string;
  draft: QuizInput;
  /** The server's draftUpdatedAt this draft is based on. */
  baseUpdatedAt: string;
  /** Bumped by every edit; `savedRevision` is the newest the server has. */
  revision: number;
  savedRevision: number;
  save: SaveState;
  /** The server's issues with the draft of `serverIssuesRevision`. */
  serverIssues: DraftIssue[];
  serverIssuesRevision: number;
  published: PublishedVersion | null;
  unpublishedChanges: boolean;
  /** The question open in the editor. */
  selected: number;
  /** The question removed last, until undone or another is removed. */
  removed: RemovedQuestion | null;
  /** The draft was put back from this tab's backup of edits the server did not have. */
  restored: boolean;
}

export interface DraftApi {
  fetchDraft(quizId: string): Promise<CourseQuizDraft>;
  saveDraft(
    quizId: string,
    draft: QuizDraftContent,
    baseUpdatedAt: string,
    options?: { keepalive?: boolean },
  ): Promise<CourseQuizDraft>;
  /** The save was refused because the draft changed elsewhere (409). */
  isStale(err: unknown): boolean;
}

export interface DraftActions {
  load: () => Promise<void>;
  /** Replaces the quiz's own fields (title, description, settings). */
  setQuiz: (patch: Partial<Omit<QuizInput, "questions">>) => void;
  setQuestion: (index: number, question: QuestionInput) => void;
  addQuestion: (kind: QuestionKind) => void;
  duplicateQuestion: (index: number) => void;
  /** Moves a question to `to`; the open question follows it. */
  moveQuestion: (from: number, to: number) => void;
  removeQuestion: (index: number) => void;
  undoRemove: () => void;
  select: (index: number) => void;
  /** Sends unsaved edits now (before publishing, and with keepalive as the page goes away). */
  flush: (options?: { keepalive?: boolean }) => Promise<void>;
  /** Conflict: drop this tab's edits and show the server's draft. */
  reload: () => Promise<void>;
  /** Conflict: save this tab's draft over the one saved elsewhere. */
  overwrite: () => Promise<void>;
  /** A draft the server changed by another route (questions copied from the bank): shown as it is. */
  adopt: (reply: CourseQuizDraft) => void;
  dismissRestored: () => void;
  /** Stops the pending timer (the page unmounts). */
  dispose: () => void;
}

export type DraftStore = StoreApi<DraftState & DraftActions>;

export interface DraftStoreOptions {
  quizId: string;
  api: DraftApi;
  backup: DraftBackup;
  debounceMs?: number;
  now?: () => number;
}

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));

/** A draft as the server stores it, shaped enough to edit: questions a list, settings an object. */
function editable(draft: Record<string, unknown>, quizId: string): QuizInput {
  const questions = Array.isArray(draft["questions"]) ? (draft["questions"] as QuestionInput[]) : [];
  const settings = typeof draft["settings"] === "object" && draft["settings"] !== null ? draft["settings"] : {};
  return { schemaVersion: 1, id: quizId, title: "", ...draft, settings, questions };
}

const clamp = (i: number, length: number) => Math.max(0, Math.min(i, length - 1));

export function createDraftStore(options: DraftStoreOptions): DraftStore {
  const { quizId, api, backup } = options;
  const debounceMs = options.debounceMs ?? DEBOUNCE_MS;
  const now = options.now ?? (() => Date.now());
  let timer: ReturnType<typeof setTimeout> | null = null;
  let inFlight: Promise<void> | null = null;

  const store = createStore<DraftState & DraftActions>()((set, get) => {
    const cancelTimer = () => {
      if (timer !== null) clearTimeout(timer);
      timer = null;
    };
    const schedule = () => {
      cancelTimer();
      timer = setTimeout(() => {
        timer = null;
        void send({});
      }, debounceMs);
    };

    /** One PUT of the newest draft, unless one is on its way (its end sends what was edited meanwhile). */
    const send = async ({ keepalive = false }: { keepalive?: boolean }): Promise<void> => {
      const s = get();
      if (s.status !== "ready" || s.save.kind === "conflict" || s.revision === s.savedRevision) return;
      if (inFlight) {
        if (keepalive) void api.saveDraft(quizId, s.draft, s.baseUpdatedAt, { keepalive }).catch(() => undefined);
        return inFlight;
      }
      const revision = s.revision;
      set({ save: { kind: "saving" } });
      const attempt = (async () => {
        try {
          const reply = await api.saveDraft(quizId, s.draft, s.baseUpdatedAt, { keepalive });
          const current = get().revision === revision;
          set({
            baseUpdatedAt: reply.draftUpdatedAt,
            savedRevision: revision,
            serverIssues: reply.issues,
            serverIssuesRevision: revision,
            published: reply.published,
            unpublishedChanges: reply.unpublishedChanges,
            title: reply.title,
            save: current ? { kind: "saved", at: now() } : { kind: "pending" },
          });
          if (current) backup.clear();
          else backup.write({ draft: get().draft, baseUpdatedAt: reply.draftUpdatedAt });
        } catch (err) {
          set({ save: api.isStale(err) ? { kind: "conflict" } : { kind: "failed", message: message(err) } });
        }
      })();
      inFlight = attempt;
      try {
        await attempt;
      } finally {
        inFlight = null;
      }
      const after = get();
      if (after.save.kind === "pending") schedule();
    };

    /** Applies an edit: kept in memory and in the backup at once, saved once editing pauses. */
    const edit = (patch: Partial<DraftState>) => {
      const s = get();
      if (s.status !== "ready") return;
      const next = { ...patch, revision: s.revision + 1 } as Partial<DraftState>;
      const conflict = s.save.kind === "conflict";
      if (!conflict && s.save.kind !== "saving") next.save = { kind: "pending" };
      set(next);
      backup.write({ draft: get().draft, baseUpdatedAt: get().baseUpdatedAt });
      if (!conflict) schedule();
    };

    const withQuestions = (questions: QuestionInput[], extra: Partial<DraftState> = {}) =>
      edit({ draft: { ...get().draft, questions }, ...extra });

    const showServer = (reply: CourseQuizDraft, extra: Partial<DraftState> = {}) => {
      const draft = editable(reply.draft, quizId);
      set({
        status: "ready",
        loadError: null,
        title: reply.title,
        draft,
        baseUpdatedAt: reply.draftUpdatedAt,
        revision: 0,
        savedRevision: 0,
        serverIssues: reply.issues,
        serverIssuesRevision: 0,
        published: reply.published,
        unpublishedChanges: reply.unpublishedChanges,
        save: { kind: "saved", at: null },
        selected: clamp(get().selected, draft.questions.length),
        ...extra,
      });
    };

    return {
      status: "loading",
      loadError: null,
      title: "",
      draft: editable({}, quizId),
      baseUpdatedAt: "",
      revision: 0,
      savedRevision: 0,
      save: { kind: "saved", at: null },
      serverIssues: [],
      serverIssuesRevision: 0,
      published: null,
      unpublishedChanges: false,
      selected: 0,
      removed: null,
      restored: false,

      async load() {
        cancelTimer();
        set({ status: "loading", loadError: null });
        let reply: CourseQuizDraft;
        try {
          reply = await api.fetchDraft(quizId);
        } catch (err) {
          set({ status: "error", loadError: message(err) });
          return;
        }
        const kept = backup.read();
        if (kept && !deepEqual(kept.draft, reply.draft)) {
          // Edits this tab made that the server does not have: shown and saved; if the draft changed elsewhere
          // since they were made, the save's 409 lets the author choose.
          showServer(reply, {
            draft: editable(kept.draft, quizId),
            baseUpdatedAt: kept.baseUpdatedAt,
            revision: 1,
            restored: true,
            save: { kind: "pending" },
          });
          await send({});
          return;
        }
        backup.clear();
        showServer(reply);
      },

      setQuiz(patch) {
        edit({ draft: { ...get().draft, ...patch } });
      },

      setQuestion(index, question) {
        const questions = [...get().draft.questions];
        if (index < 0 || index >= questions.length) return;
        questions[index] = question;
        withQuestions(questions);
      },

      addQuestion(kind) {
        const questions = get().draft.questions;
        const q = newQuestion(kind, freeId(questions.map((x) => x.id)));
        withQuestions([...questions, q], { selected: questions.length });
      },

      duplicateQuestion(index) {
        const questions = get().draft.questions;
        const q = questions[index];
        if (!q) return;
        const copy = {
          ...structuredClone(q),
          id: copyId(
            q.id,
            questions.map((x) => x.id),
          ),
        };
        withQuestions([...questions.slice(0, index + 1), copy, ...questions.slice(index + 1)], {
          selected: index + 1,
        });
      },

      moveQuestion(from, to) {
        const questions = [...get().draft.questions];
        if (from < 0 || from >= questions.length || to < 0 || to >= questions.length || from === to) return;
        const [moved] = questions.splice(from, 1);
        questions.splice(to, 0, moved!);
        const sel = get().selected;
        const selected =
          sel === from ? to : sel > from && sel <= to ? sel - 1 : sel < from && sel >= to ? sel + 1 : sel;
        withQuestions(questions, { selected });
      },

      removeQuestion(index) {
        const questions = get().draft.questions;
        const q = questions[index];
        if (!q) return;
        const rest = questions.filter((_, i) => i !== index);
        const sel = get().selected;
        const selected = clamp(sel > index ? sel - 1 : sel, rest.length);
        withQuestions(rest, { removed: { question: q, index }, selected });
      },

      undoRemove() {
        const removed = get().removed;
        if (!removed) return;
        const questions = [...get().draft.questions];
        const index = Math.min(removed.index, questions.length);
        questions.splice(index, 0, removed.question);
        withQuestions(questions, { removed: null, selected: index });
      },

      select(index) {
        set({ selected: clamp(index, get().draft.questions.length) });
      },

      async flush(opts = {}) {
        cancelTimer();
        if (inFlight) await inFlight;
        await send(opts);
      },

      async reload() {
        backup.clear();
        await get().load();
      },

      async overwrite() {
        if (get().save.kind !== "conflict") return;
        let reply: CourseQuizDraft;
        try {
          reply = await api.fetchDraft(quizId);
        } catch (err) {
          set({ save: { kind: "failed", message: message(err) } });
          return;
        }
        // This tab's draft, on the version saved elsewhere: the next save replaces that one.
        set({ baseUpdatedAt: reply.draftUpdatedAt, save: { kind: "pending" } });
        backup.write({ draft: get().draft, baseUpdatedAt: reply.draftUpdatedAt });
        await send({});
      },

      adopt(reply) {
        cancelTimer();
        backup.clear();
        showServer(reply, { removed: null });
      },

      dismissRestored() {
        set({ restored: false });
      },

      dispose() {
        cancelTimer();
      },
    };
  });
  return store;
}

/** Whether the author has edits the server does not have yet. */
export const hasUnsaved = (s: DraftState): boolean => s.revision !== s.savedRevision;
