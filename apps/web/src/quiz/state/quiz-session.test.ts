// The quiz session against a model of the API (attempts, versioned saves, deadlines) and the real study store with
// data set dependencies made in code, under fake timers: resume, answers saved, a parameter task's RenderParams as
// its answer, conflicts from another device, extra time, and the submit at the deadline.
import {
  StudentQuizSchema,
  defaultRenderParams,
  type AnswerRecord,
  type AnswerValue,
  type AttemptSummary,
  type AttemptView,
  type Placement,
  type DatasetVariableView,
  type DatasetView,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { createVolume } from "@volumevisual/volume";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { DatasetDeps } from "../../study/data/dataset-deps.ts";
import { createStudyStore } from "../../study/store/study-store.ts";
import type { PutOutcome, StartedAttempt } from "../api/quiz-api.ts";
import { memoryAnswerBackup } from "../save/answer-backup.ts";
import { DEBOUNCE_MS } from "../save/answer-saver.ts";
import { POLL_MS, QuizSession, type QuizServices } from "./quiz-session.ts";
import { createQuizSlice, type QuizSlice } from "./quiz-slice.ts";

const initial: RenderParams = defaultRenderParams({ dataset: { id: "ds" }, valueRange: [0, 255] });

const quiz = StudentQuizSchema.parse({
  id: "t",
  title: "Test quiz",
  description: "",
  questions: [
    {
      id: "q1",
      title: "Q1",
      kind: "single-choice",
      prompt: "Pick",
      points: 10,
      options: [
        { id: "a", text: "A" },
        { id: "b", text: "B" },
      ],
    },
    { id: "q2", title: "Q2", kind: "text", prompt: "Say", points: 10, maxLength: 100 },
    {
      id: "q3",
      title: "Q3",
      kind: "parameter-task",
      prompt: "Light it",
      points: 10,
      referenceImage: "dvr",
      gradedAspects: [{ label: "Lighting on", points: 10, byPerson: false }],
      scene: { dataset: { id: "ds" }, panel: "switch", controls: { lighting: true }, initial },
    },
  ],
});

function variable(): DatasetVariableView {
  return {
    id: "value",
    name: "Value",
    unit: "",
    type: "uint8",
    range: [0, 255],
    fileBytes: 8,
    fileName: "ds.nrrd",
    defaults: {
      transferFunction: initial.transferFunction,
      view: initial.view,
      samplingRate: 1,
      lighting: initial.lighting,
      isovalue: 100,
      background: "#ffffff",
    },
    urls: { volume: "v", renderParams: "p", stats: "s", similarity: "m", similarityImage: "" },
    build: { state: "built", builtAt: "", isovalues: 1, representatives: [] },
  };
}
const dataset: DatasetView = {
  id: "ds",
  title: "DS",
  domain: "scientific",
  set: "quiz",
  dims: [2, 2, 2],
  spacing: [1, 1, 1],
  spacingUnit: "voxel",
  description: "",
  defaultVariable: "value",
  credit: { acknowledgement: "a", license: "l", source: "s" },
  paper: null,
  notes: [],
  defaults: variable().defaults,
  url: "/api/datasets/ds",
  variables: [variable()],
};
const emptyMesh = () => ({ positions: new Float32Array(), normals: new Float32Array(), indices: new Uint32Array() });
const deps: DatasetDeps = {
  fetchCatalogue: () => Promise.resolve({ version: 1, datasets: [dataset] }),
  fetchDataset: () => Promise.resolve(dataset),
  // The data set's own defaults differ from the question's initial state (Reset All must use the question's).
  fetchRenderParams: () => Promise.resolve({ ...initial, samplingRate: 2 }),
  fetchVolume: () =>
    Promise.resolve(
      createVolume({ dims: [2, 2, 2], spacing: [1, 1, 1], origin: [0, 0, 0], type: "uint8", data: new Uint8Array(8) }),
    ),
  fetchStats: () =>
    Promise.resolve({
      dataset: "ds",
      variable: "value",
      dims: [2, 2, 2],
      type: "uint8",
      spacing: [1, 1, 1],
      range: [0, 255],
      mean: 0,
      std: 0,
      histogram: { min: 0, max: 255, counts: [], nonFinite: 0 },
      gradient: { min: 0, max: 0, mean: 0, p50: 0, p90: 0, p99: 0, histogram: { min: 0, max: 0, counts: [] } },
    }),
  fetchSimilarity: () =>
    Promise.resolve({
      dataset: "ds",
      variable: "value",
      isovalues: [],
      matrix: [],
      representatives: [],
      representativeIndices: [],
      selectionOrder: [],
      selectionPriority: [],
      grid: { dims: [1, 1, 1], blockSize: 1 },
    }),
  fetchMesh: () => Promise.resolve(emptyMesh()),
  extractMesh: () => Promise.resolve(emptyMesh()),
  dispose: () => undefined,
};

/** The API's rules for one student's attempt. */
class FakeApi implements QuizServices {
  attempt: AttemptSummary | null = null;
  answers = new Map<string, AnswerRecord>();
  puts: { questionId: string; version: number; value: AnswerValue }[] = [];
  timeLimitMs: number | null = null;
  backups = new Map<string, ReturnType<typeof memoryAnswerBackup>>();

  /** A request's round trip: the reply comes in a later task. */
  private network = () => Promise.resolve();

  private view(): AttemptView {
    return {
      attempt: this.attempt!,
      serverTime: new Date().toISOString(),
      quiz,
      answers: [...this.answers.values()],
      results: null,
    };
  }
  private started(): StartedAttempt {
    return { view: this.view(), created: false, sentAt: Date.now(), receivedAt: Date.now() };
  }
  /** As the server: saves are taken until 5 s after the deadline, and then a read closes the attempt. */
  private overdue(graceMs = 5000) {
    const a = this.attempt;
    return a?.status === "in_progress" && a.deadlineAt !== null && Date.parse(a.deadlineAt) + graceMs < Date.now();
  }
  private closeIfOverdue() {
    const a = this.attempt;
    if (a && this.overdue())
      this.attempt = { ...a, status: "submitted", submittedAt: new Date().toISOString(), submitReason: "deadline" };
  }

  fetchPlacement = async (): Promise<Placement> => {
    await this.network();
    this.closeIfOverdue();
    return {
      id: "00000000-0000-4000-8000-000000000001",
      title: "Test",
      quiz: { id: "t", title: "Test quiz", description: "", questionCount: 3, maxScore: 30 },
      settings: {
        attemptsAllowed: 2,
        timeLimitMinutes: null,
        dueAt: null,
        releasePolicy: "hold",
        revealAnswers: "after_due_date",
        anonymousGrading: false,
      },
      me: { extraTimeMinutes: 0, extraAttempts: 0, attemptsLeft: 2, attempts: this.attempt ? [this.attempt] : [] },
    };
  };
  startAttempt = async (): Promise<StartedAttempt> => {
    await this.network();
    this.closeIfOverdue();
    if (!this.attempt || this.attempt.status !== "in_progress") {
      const now = Date.now();
      this.attempt = {
        id: "00000000-0000-4000-8000-0000000000a1",
        placementId: "00000000-0000-4000-8000-000000000001",
        number: 1,
        status: "in_progress",
        startedAt: new Date(now).toISOString(),
        deadlineAt: this.timeLimitMs === null ? null : new Date(now + this.timeLimitMs).toISOString(),
        submittedAt: null,
        submitReason: null,
        gradingState: "not_submitted",
        releasedAt: null,
        score: null,
        maxScore: 30,
      };
    }
    return this.started();
  };
  fetchAttempt = async (): Promise<StartedAttempt> => {
    await this.network();
    this.closeIfOverdue();
    return this.started();
  };
  submitAttempt = async (): Promise<AttemptSummary> => {
    await this.network();
    this.closeIfOverdue();
    if (this.attempt!.status === "in_progress")
      this.attempt = { ...this.attempt!, status: "submitted", submitReason: "student", gradingState: "pending" };
    return this.attempt!;
  };
  putAnswer = async (
    _attemptId: string,
    questionId: string,
    request: { version: number; value: AnswerValue },
  ): Promise<PutOutcome> => {
    await this.network();
    this.puts.push({ questionId, ...request });
    this.closeIfOverdue();
    if (this.attempt?.status !== "in_progress") return { kind: "closed", message: "closed" };
    const current = this.answers.get(questionId);
    if (current && current.version >= request.version)
      return { kind: "stale", code: "stale_version", message: "stale" };
    this.answers.set(questionId, { questionId, ...request, savedAt: new Date().toISOString() });
    return { kind: "saved", version: request.version, savedAt: new Date().toISOString() };
  };
  backup = (attemptId: string) => {
    let b = this.backups.get(attemptId);
    if (!b) this.backups.set(attemptId, (b = memoryAnswerBackup()));
    return b;
  };
}

const env = () => ({
  window: new EventTarget(),
  document: Object.assign(new EventTarget(), { visibilityState: "visible" }),
});

let api: FakeApi;
beforeEach(() => {
  vi.useFakeTimers({ now: Date.parse("2026-03-01T10:00:00Z") });
  api = new FakeApi();
});
afterEach(() => {
  vi.useRealTimers();
});

function session(e = env()) {
  const store = createStudyStore<QuizSlice>({ deps, extra: createQuizSlice });
  const s = new QuizSession(store, api, e as never);
  return { store, s, quiz: () => store.getState().quiz, e };
}

describe("QuizSession", () => {
  it("shows the start page, starts, and saves an answer", async () => {
    const { s, quiz } = session();
    await s.open("p");
    expect(quiz().phase).toBe("intro");
    await s.start();
    expect(quiz().phase).toBe("taking");
    expect(quiz().currentId).toBe("q1");
    s.answer("q1", { kind: "single-choice", optionId: "b" });
    expect(quiz().save.kind).toBe("saving");
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(api.answers.get("q1")?.value).toEqual({ kind: "single-choice", optionId: "b" });
    expect(quiz().save.kind).toBe("saved");
  });

  it("resumes a running attempt at the first unanswered question, with the saved answers", async () => {
    await api.startAttempt();
    api.answers.set("q1", {
      questionId: "q1",
      version: 3,
      value: { kind: "single-choice", optionId: "a" },
      savedAt: "",
    });
    const { s, quiz } = session();
    await s.open("p");
    expect(quiz().phase).toBe("taking");
    expect(quiz().currentId).toBe("q2");
    expect(quiz().answers["q1"]).toEqual({ kind: "single-choice", optionId: "a" });
    s.answer("q1", { kind: "single-choice", optionId: "b" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(api.puts.at(-1)?.version).toBe(4);
  });

  it("opens a parameter task's data set where it starts, saves the panel's parameters, and resets to the question", async () => {
    await api.startAttempt();
    const { s, store, quiz } = session();
    await s.open("p", "q3");
    await vi.advanceTimersByTimeAsync(0);
    expect(quiz().currentId).toBe("q3");
    expect(store.getState().params).toEqual(initial);
    // Loading the question is not an answer.
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS * 2);
    expect(api.puts).toEqual([]);
    store.getState().setLighting({ ambient: 0.1 });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    const saved = api.answers.get("q3")?.value;
    expect(saved?.kind === "parameter-task" && saved.params.lighting.ambient).toBe(0.1);
    expect(store.getState().defaults).toEqual(initial);
    store.getState().resetAll();
    expect(store.getState().params?.samplingRate).toBe(initial.samplingRate);
    // Back on the question later, the panel shows the answer, not the initial state.
    s.goTo("q1");
    s.goTo("q3");
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(store.getState().params).toEqual(initial);
    store.getState().setLighting({ ambient: 0.2 });
    s.goTo("q1");
    s.goTo("q3");
    await vi.advanceTimersByTimeAsync(0);
    expect(store.getState().params?.lighting.ambient).toBe(0.2);
  });

  it("keeps a newer answer from another device and tells the student", async () => {
    await api.startAttempt();
    const { s, quiz } = session();
    await s.open("p", "q2");
    api.answers.set("q2", {
      questionId: "q2",
      version: 5,
      value: { kind: "text", text: "from the laptop" },
      savedAt: "",
    });
    s.answer("q2", { kind: "text", text: "from the stale tab" });
    await vi.advanceTimersByTimeAsync(DEBOUNCE_MS);
    expect(api.answers.get("q2")?.value).toEqual({ kind: "text", text: "from the laptop" });
    expect(quiz().answers["q2"]).toEqual({ kind: "text", text: "from the laptop" });
    expect(
      quiz()
        .notices.map((n) => n.text)
        .join(),
    ).toMatch(/Q2 was saved from another tab or device/);
  });

  it("picks up answers saved elsewhere and extra time on its polls", async () => {
    api.timeLimitMs = 10 * 60_000;
    await api.startAttempt();
    const { s, quiz } = session();
    await s.open("p");
    const before = s.remaining()!;
    api.answers.set("q2", { questionId: "q2", version: 1, value: { kind: "text", text: "phone" }, savedAt: "" });
    api.attempt = {
      ...api.attempt!,
      deadlineAt: new Date(Date.parse(api.attempt!.deadlineAt!) + 15 * 60_000).toISOString(),
    };
    await vi.advanceTimersByTimeAsync(POLL_MS);
    expect(quiz().answers["q2"]).toEqual({ kind: "text", text: "phone" });
    expect(s.remaining()! - before).toBeGreaterThan(14 * 60_000);
    expect(quiz().notices.map((n) => n.text)).toContain("You were given more time.");
  });

  it("submits at the deadline after saving what is pending", async () => {
    api.timeLimitMs = 60_000;
    const { s, quiz } = session();
    await s.open("p");
    await s.start();
    await vi.advanceTimersByTimeAsync(59_000);
    s.answer("q2", { kind: "text", text: "last second" });
    await vi.advanceTimersByTimeAsync(1_000);
    expect(quiz().phase).toBe("submitted");
    expect(api.answers.get("q2")?.value).toEqual({ kind: "text", text: "last second" });
    expect(
      quiz()
        .notices.map((n) => n.text)
        .join(),
    ).toMatch(/Time is up/);
  });

  it("flushes with keepalive when the page is hidden, and stops listening once submitted", async () => {
    const e = env();
    const { s } = session(e);
    await s.open("p");
    await s.start();
    s.answer("q2", { kind: "text", text: "closing the tab" });
    e.document.visibilityState = "hidden";
    e.document.dispatchEvent(new Event("visibilitychange"));
    await vi.advanceTimersByTimeAsync(0);
    expect(api.answers.get("q2")?.value).toEqual({ kind: "text", text: "closing the tab" });
    await s.submit();
    const puts = api.puts.length;
    e.window.dispatchEvent(new Event("pagehide"));
    await vi.advanceTimersByTimeAsync(POLL_MS * 2);
    expect(api.puts.length).toBe(puts);
  });
});
