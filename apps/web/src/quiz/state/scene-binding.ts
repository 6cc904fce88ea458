// A question's data set in the rendering panel: the study store's viewer and dataset slices, shared with the study
// component. A question opens with its answer's parameters, or where the student left it, or where it starts;
// parameters that came from the server go in without counting as the student's change; and every change the student
// makes is a parameter task's answer (`onAnswer`) or, for any other question, only remembered as where the student
// left it (exploring is not an answer).
import { sameDataset, type RenderParams, type StudentQuestion } from "@volumevisual/quiz-schema";
import { questionOf, type QuizStore } from "./quiz-slice.ts";

export class SceneBinding {
  /** Where the student left each data set question that is not a parameter task. */
  private readonly memory = new Map<string, RenderParams>();
  /** The store generation of the current question's data set, once its parameters are in. */
  private generation: number | null = null;
  /** Parameters are being put in the panel from the server: not a change of the student's. */
  private applying = false;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly store: QuizStore,
    /** The session's epoch (bumped when it opens or closes): a data set arriving under an older one is not shown. */
    private readonly epoch: () => number,
    private readonly onAnswer: (questionId: string, params: RenderParams) => void,
  ) {
    this.unsubscribe = store.subscribe((s, prev) => this.onStoreChange(s.params, prev.params, s.load.generation));
  }

  /** Puts the question's data set in the panel with the answer's parameters, or where the question starts. */
  async show(question: StudentQuestion): Promise<void> {
    const scene = question.scene;
    this.generation = null;
    if (!scene) return;
    const answer = this.store.getState().quiz.answers[question.id];
    const params = answer?.kind === "parameter-task" ? answer.params : (this.memory.get(question.id) ?? scene.initial);
    const ref = scene.dataset.variable
      ? { id: scene.dataset.id, variable: scene.dataset.variable }
      : { id: scene.dataset.id };
    const epoch = this.epoch();
    await this.store.getState().openDataset(ref, () => ({ params, viewMode: "side-by-side" }));
    if (epoch !== this.epoch() || this.store.getState().quiz.currentId !== question.id) return;
    const s = this.store.getState();
    if (s.params === null) return;
    // Reset All goes back to where the question starts, not to the data set's defaults.
    this.store.setState({ defaults: scene.initial });
    this.generation = s.load.generation;
  }

  /** Shows parameters that came from the server in the panel, without saving them back as a change. */
  apply(question: StudentQuestion, params: RenderParams): void {
    const s = this.store.getState();
    if (this.generation === null || s.load.generation !== this.generation || !s.params) {
      void this.show(question);
      return;
    }
    this.applying = true;
    try {
      s.restoreViewState({ params, viewMode: "side-by-side" });
    } finally {
      this.applying = false;
    }
  }

  /** Stops following the store. */
  dispose(): void {
    this.unsubscribe();
  }

  private onStoreChange(params: RenderParams | null, prev: RenderParams | null, generation: number): void {
    if (this.applying || params === prev || params === null || prev === null) return;
    if (generation !== this.generation) return;
    const question = questionOf(this.store.getState().quiz);
    if (!question?.scene || !sameDataset(params.dataset, question.scene.dataset)) return;
    if (question.kind === "parameter-task") this.onAnswer(question.id, params);
    else this.memory.set(question.id, params);
  }
}
