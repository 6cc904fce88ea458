// The quiz attempt's slice of the study store (beside its viewer and dataset slices, study-store.ts): the attempt
// as the server last described it, the answers this tab shows, where the student is, and how saving goes. The
// study component's viewer and dataset slices beside it drive the question's rendering panel. Behaviour lives in
// QuizSession (quiz-session.ts); this is state only, so components read it with selectors.
import type { AnswerValue, AttemptView, Placement, RenderMode, StudentQuestion } from "@volumevisual/quiz-schema";
import { useStore } from "zustand";
import type { StateCreator } from "zustand/vanilla";
import { useStudyStoreApi } from "../../study/store/context.tsx";
import type { StudyState, StudyStore } from "../../study/store/study-store.ts";
import type { SaveStatus } from "../save/answer-saver.ts";

export type QuizPhase =
  /** Reading the placement and the student's attempts. */
  | "loading"
  /** No attempt running: the quiz's description and a Start button (or the attempts so far). */
  | "intro"
  | "taking"
  /** Looking at a submitted attempt: waiting for grading, or the released scores. */
  | "submitted"
  | "error";

export interface QuizNotice {
  id: number;
  tone: "info" | "warning" | "error";
  text: string;
}

export interface QuizState {
  phase: QuizPhase;
  placement: Placement | null;
  /** The attempt on screen, as the server last sent it. */
  view: AttemptView | null;
  error: string | null;
  currentId: string | null;
  /** What this tab shows for each question: the student's newest change, saved or not. */
  answers: Readonly<Record<string, AnswerValue>>;
  save: SaveStatus;
  /** The server's clock minus this one (ms), for the timer. */
  clockOffsetMs: number;
  notices: readonly QuizNotice[];
  /** Which rendering a DVR/IR switch question shows now. */
  panelMode: RenderMode;
  /** A submit is on its way (the student's, or the timer's at the deadline). */
  submitting: null | "student" | "deadline";
  /** Starting an attempt failed, or is in flight. */
  starting: boolean;
}

export interface QuizSlice {
  quiz: QuizState;
}

export const initialQuizState = (): QuizState => ({
  phase: "loading",
  placement: null,
  view: null,
  error: null,
  currentId: null,
  answers: {},
  save: { kind: "saved", at: null },
  clockOffsetMs: 0,
  notices: [],
  panelMode: "dvr",
  submitting: null,
  starting: false,
});

export const createQuizSlice: StateCreator<StudyState & QuizSlice, [], [], QuizSlice> = () => ({
  quiz: initialQuizState(),
});

export type QuizStore = StudyStore<QuizSlice>;

/** A question of the attempt on screen by id; the current one without an id. */
export function questionOf(state: QuizState, id: string | null = state.currentId): StudentQuestion | undefined {
  return state.view?.quiz.questions.find((q) => q.id === id);
}

export function useQuiz<T>(selector: (state: QuizState) => T): T {
  return useStore(useStudyStoreApi() as QuizStore, (s) => selector(s.quiz));
}
