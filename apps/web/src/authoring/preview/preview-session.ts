// The student's own player components (quiz/player/) run against a quiz store and a QuizSession. The editor's
// preview gives them one of each that never reaches the server: the drafted quiz's questions as a student would
// receive them (toStudentQuestion), as if an attempt were open, with answers kept on the page only, so the author
// can click through options and type an answer exactly as a student does. Previous and Next move the editor's
// open question.
import type { AnswerValue, AttemptView, StudentQuestion } from "@volumevisual/quiz-schema";
import type { DatasetDeps } from "../../study/data/dataset-deps.ts";
import { createStudyStore } from "../../study/store/study-store.ts";
import { QuizSession, type QuizServices } from "../../quiz/state/quiz-session.ts";
import { createQuizSlice, type QuizSlice, type QuizStore } from "../../quiz/state/quiz-slice.ts";

const nothing = () => Promise.reject(new Error("The preview does not reach the server."));

/** The preview shows no data set: the panel of a data set question is the parameter task editor's business. */
const noDatasets: DatasetDeps = {
  fetchCatalogue: nothing,
  fetchDataset: nothing,
  fetchRenderParams: nothing,
  fetchVolume: nothing,
  fetchStats: nothing,
  fetchSimilarity: nothing,
  fetchMesh: nothing,
  extractMesh: nothing,
  dispose: () => undefined,
};

const noServices: QuizServices = {
  fetchPlacement: nothing,
  startAttempt: nothing,
  fetchAttempt: nothing,
  submitAttempt: nothing,
  putAnswer: nothing,
  backup: () => ({ read: () => ({}), write: () => undefined, remove: () => undefined, clear: () => undefined }),
};

export class PreviewSession extends QuizSession {
  constructor(
    private readonly previewStore: QuizStore,
    private readonly onStep: (delta: -1 | 1) => void,
  ) {
    super(previewStore, noServices);
  }

  override answer(questionId: string, value: AnswerValue): void {
    const quiz = this.previewStore.getState().quiz;
    this.previewStore.setState({ quiz: { ...quiz, answers: { ...quiz.answers, [questionId]: value } } });
  }

  override step(delta: -1 | 1): void {
    this.onStep(delta);
  }
}

const PREVIEW_ATTEMPT = "00000000-0000-4000-8000-000000000000";

export function createPreviewStore(): QuizStore {
  return createStudyStore<QuizSlice>({ deps: noDatasets, extra: createQuizSlice });
}

/** Shows `questions` as an open attempt with `currentId` on screen; answers given so far are kept. */
export function showInPreview(store: QuizStore, questions: StudentQuestion[], currentId: string): void {
  const now = new Date(0).toISOString();
  const view: AttemptView = {
    attempt: {
      id: PREVIEW_ATTEMPT,
      placementId: PREVIEW_ATTEMPT,
      number: 1,
      status: "in_progress",
      startedAt: now,
      deadlineAt: null,
      submittedAt: null,
      submitReason: null,
      gradingState: "not_submitted",
      releasedAt: null,
      score: null,
      maxScore: questions.reduce((n, q) => n + q.points, 0),
    },
    serverTime: now,
    quiz: { id: "preview", title: "", description: "", questions },
    answers: [],
    results: null,
  };
  const quiz = store.getState().quiz;
  store.setState({ quiz: { ...quiz, phase: "taking", view, currentId } });
}
