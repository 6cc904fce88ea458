// One student's visit to a quiz placement (ARCHITECTURE.md, "Quiz player"): find or start the attempt, show its
// questions in the attempt's order, keep every change saved (AnswerSaver), submit at the deadline
// (deadline-timer.ts; the server enforces it too), pick up changes made elsewhere (another tab, another device, the
// instructor's extra time) by asking the server again (attempt-watch.ts: every POLL_MS and whenever the page comes
// back), and show a question's data set in the rendering panel (scene-binding.ts). A parameter task's answer is the
// panel's RenderParams: every change of them is saved like any other answer.
import type { AnswerValue, AttemptSummary, Placement, RenderMode, StudentQuestion } from "@volumevisual/quiz-schema";
import type { PutOutcome, StartedAttempt } from "../api/quiz-api.ts";
import type { AnswerBackup } from "../save/answer-backup.ts";
import { AnswerSaver } from "../save/answer-saver.ts";
import { clockOffset, remainingMs } from "../timer/clock.ts";
import { isAnswered, questionLabels } from "./answered.ts";
import { watchAttempt, type QuizEnvironment } from "./attempt-watch.ts";
import { DeadlineTimer } from "./deadline-timer.ts";
import { initialQuizState, questionOf, type QuizNotice, type QuizState, type QuizStore } from "./quiz-slice.ts";
import { SceneBinding } from "./scene-binding.ts";

export { POLL_MS, type QuizEnvironment } from "./attempt-watch.ts";

export interface QuizServices {
  fetchPlacement(placementId: string): Promise<Placement>;
  startAttempt(placementId: string): Promise<StartedAttempt>;
  fetchAttempt(attemptId: string): Promise<StartedAttempt>;
  submitAttempt(attemptId: string): Promise<AttemptSummary>;
  putAnswer(
    attemptId: string,
    questionId: string,
    request: { version: number; value: AnswerValue },
    options: { keepalive: boolean },
  ): Promise<PutOutcome>;
  backup(attemptId: string): AnswerBackup;
}

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));

function closedBecause(reason: AttemptSummary["submitReason"]): string {
  switch (reason) {
    case "deadline":
      return "Time is up: the server submitted your attempt at its deadline, with every answer saved by then.";
    case "staff":
      return "Your instructor closed this attempt. Every answer saved before then is kept.";
    default:
      return "This attempt was submitted in another tab or on another device. Every answer saved before then is kept.";
  }
}

export class QuizSession {
  private saver: AnswerSaver | null = null;
  private attemptId: string | null = null;
  private placementId = "";
  /** The question the address named when the page opened (a reload comes back to it). */
  private preferredQuestion: string | null = null;
  /** Stops the polls and the page's events of the attempt being taken. */
  private stopWatching: (() => void) | null = null;
  private readonly deadline: DeadlineTimer;
  private readonly scene: SceneBinding;
  private noticeId = 0;
  /** Bumped by open() and close(): work begun under an older epoch drops its results. */
  private epoch = 0;

  constructor(
    private readonly store: QuizStore,
    private readonly services: QuizServices,
    private readonly env: QuizEnvironment = { window, document },
  ) {
    this.scene = new SceneBinding(
      store,
      () => this.epoch,
      (questionId, params) => this.answer(questionId, { kind: "parameter-task", params }),
    );
    this.deadline = new DeadlineTimer({
      remaining: () => this.remaining(),
      active: () => this.state.phase === "taking",
      onDeadline: () => void this.submit("deadline"),
    });
  }

  private get state(): QuizState {
    return this.store.getState().quiz;
  }

  private patch(patch: Partial<QuizState>): void {
    this.store.setState({ quiz: { ...this.state, ...patch } });
  }

  notify(tone: QuizNotice["tone"], text: string): void {
    this.patch({ notices: [...this.state.notices, { id: ++this.noticeId, tone, text }] });
  }

  dismissNotice(id: number): void {
    this.patch({ notices: this.state.notices.filter((n) => n.id !== id) });
  }

  /** Opens a placement: resumes the running attempt, or shows the start page or the last submitted attempt. */
  async open(placementId: string, preferredQuestion: string | null = null): Promise<void> {
    const epoch = ++this.epoch;
    this.placementId = placementId;
    this.preferredQuestion = preferredQuestion;
    this.store.setState({ quiz: initialQuizState() });
    try {
      const placement = await this.services.fetchPlacement(placementId);
      if (epoch !== this.epoch) return;
      this.patch({ placement });
      const attempts = placement.me?.attempts ?? [];
      if (attempts.some((a) => a.status === "in_progress")) {
        const started = await this.services.startAttempt(placementId);
        if (epoch === this.epoch) await this.take(started, preferredQuestion);
      } else if (attempts.length > 0) {
        await this.review(attempts[attempts.length - 1]!.id);
      } else this.patch({ phase: "intro" });
    } catch (err) {
      if (epoch === this.epoch) this.patch({ phase: "error", error: message(err) });
    }
  }

  /** Starts a new attempt (or resumes one a second device started meanwhile). */
  async start(): Promise<void> {
    this.patch({ starting: true });
    const epoch = this.epoch;
    try {
      const started = await this.services.startAttempt(this.placementId);
      if (epoch === this.epoch) await this.take(started, this.preferredQuestion);
    } catch (err) {
      this.notify("error", `The attempt could not be started: ${message(err)}`);
    } finally {
      this.patch({ starting: false });
    }
  }

  /** Shows a submitted attempt: its answers, and its scores once released. */
  async review(attemptId: string): Promise<void> {
    const epoch = this.epoch;
    const [started, placement] = await Promise.all([
      this.services.fetchAttempt(attemptId),
      // The attempts list and the attempts left changed if this attempt has just been submitted.
      this.services.fetchPlacement(this.placementId).catch(() => this.state.placement),
    ]);
    if (epoch !== this.epoch) return;
    this.stopTaking();
    this.saver = null;
    this.attemptId = attemptId;
    const answers = Object.fromEntries(started.view.answers.map((a) => [a.questionId, a.value]));
    this.patch({
      placement,
      phase: started.view.attempt.status === "in_progress" ? "taking" : "submitted",
      view: started.view,
      answers,
      currentId: null,
      clockOffsetMs: clockOffset(started.view.serverTime, started.sentAt, started.receivedAt),
    });
  }

  private async take(started: StartedAttempt, preferredQuestion: string | null): Promise<void> {
    const { view } = started;
    if (view.attempt.status !== "in_progress") {
      await this.review(view.attempt.id);
      return;
    }
    this.stopTaking();
    this.attemptId = view.attempt.id;
    const attemptId = view.attempt.id;
    const saver = new AnswerSaver({
      put: (q, request, options) => this.services.putAnswer(attemptId, q, request, options),
      backup: this.services.backup(attemptId),
      onStatus: (save) => this.patch({ save }),
      onStale: (q) => void this.onStale(q),
      onClosed: () => void this.onClosed(),
    });
    this.saver = saver;
    saver.load(view.answers);
    const restored = saver.restoreBackup();
    const answers: Record<string, AnswerValue> = {};
    for (const q of view.quiz.questions) {
      const v = saver.value(q.id);
      if (v) answers[q.id] = v;
    }
    const questions = view.quiz.questions;
    const resumeAt =
      questions.find((q) => q.id === preferredQuestion) ??
      questions.find((q) => !isAnswered(answers[q.id])) ??
      questions[0];
    this.patch({
      phase: "taking",
      view,
      answers,
      clockOffsetMs: clockOffset(view.serverTime, started.sentAt, started.receivedAt),
      save: saver.status(),
    });
    if (restored.length > 0)
      this.notify(
        "info",
        `Changes this device had not saved yet were put back and are being saved (${this.labels(restored)}).`,
      );
    this.stopWatching = watchAttempt(this.env, {
      refresh: () => void this.refresh(),
      flush: () => void this.saver?.flush({ keepalive: true }),
      retry: () => this.saver?.retryNow(),
    });
    this.deadline.arm();
    if (resumeAt) this.goTo(resumeAt.id);
  }

  goTo(questionId: string): void {
    const question = this.question(questionId);
    if (!question || questionId === this.state.currentId) return;
    this.patch({ currentId: questionId, panelMode: question.scene?.panel === "ir" ? "ir" : "dvr" });
    void this.scene.show(question);
  }

  /** The question before or after the current one in the attempt's order. */
  step(delta: -1 | 1): void {
    const questions = this.state.view?.quiz.questions ?? [];
    const i = questions.findIndex((q) => q.id === this.state.currentId);
    const next = questions[i + delta];
    if (next) this.goTo(next.id);
  }

  answer(questionId: string, value: AnswerValue): void {
    if (this.state.phase !== "taking" || !this.saver || this.state.submitting) return;
    this.patch({ answers: { ...this.state.answers, [questionId]: value } });
    this.saver.change(questionId, value);
  }

  setPanelMode(mode: RenderMode): void {
    this.patch({ panelMode: mode });
  }

  retrySaves(): void {
    this.saver?.retryNow();
  }

  /** Saves what is unsaved, then submits. `deadline`: the timer ran out (the server may have closed it already). */
  async submit(reason: "student" | "deadline" = "student"): Promise<void> {
    const attemptId = this.attemptId;
    if (!attemptId || this.state.submitting) return;
    this.patch({ submitting: reason });
    try {
      await this.saver?.flush();
      const unsaved = this.saver?.unsavedQuestions() ?? [];
      await this.services.submitAttempt(attemptId);
      this.saver?.close("Submitted.");
      await this.review(attemptId);
      if (reason === "deadline")
        this.notify("info", "Time is up: your attempt was submitted with every answer saved by the deadline.");
      else this.notify("info", "Your attempt is submitted.");
      if (unsaved.length > 0)
        this.notify(
          "warning",
          `These changes could not be saved before the submit and are not part of it: ${this.labels(unsaved)}.`,
        );
    } catch (err) {
      this.notify("error", `The attempt could not be submitted: ${message(err)}. Your answers are saved; try again.`);
      // The server closes an overdue attempt by itself; a refresh shows it.
      void this.refresh();
    } finally {
      this.patch({ submitting: null });
    }
  }

  /** Asks the server what changed: the deadline, closure, and answers saved elsewhere (questions without unsaved changes here). */
  async refresh(replace: ReadonlySet<string> = new Set()): Promise<void> {
    const attemptId = this.attemptId;
    if (!attemptId || !this.saver) return;
    let started: StartedAttempt;
    try {
      started = await this.services.fetchAttempt(attemptId);
    } catch {
      return; // Offline or the server restarting: the next poll asks again.
    }
    if (attemptId !== this.attemptId || !this.saver) return;
    const { view } = started;
    const clockOffsetMs = clockOffset(view.serverTime, started.sentAt, started.receivedAt);
    if (view.attempt.status !== "in_progress") {
      this.saver.close("This attempt is closed.");
      this.stopTaking();
      const answers = Object.fromEntries(view.answers.map((a) => [a.questionId, a.value]));
      this.patch({ phase: "submitted", view, answers, clockOffsetMs });
      this.notify("info", closedBecause(view.attempt.submitReason));
      return;
    }
    this.saver.load(view.answers, replace);
    const answers = { ...this.state.answers };
    const changedHere: string[] = [];
    for (const q of view.quiz.questions) {
      const v = this.saver.value(q.id);
      if (v && JSON.stringify(v) !== JSON.stringify(answers[q.id])) {
        answers[q.id] = v;
        changedHere.push(q.id);
      }
    }
    const previousDeadline = this.state.view?.attempt.deadlineAt ?? null;
    this.patch({ view, answers, clockOffsetMs });
    if (view.attempt.deadlineAt !== previousDeadline) {
      this.deadline.arm();
      if (previousDeadline !== null && view.attempt.deadlineAt !== null) {
        const later = Date.parse(view.attempt.deadlineAt) > Date.parse(previousDeadline);
        this.notify("info", later ? "You were given more time." : "The time limit of this attempt has changed.");
      }
    }
    // The rendering panel follows a parameter answer saved on another device.
    const current = questionOf(this.state);
    const shown = current ? answers[current.id] : undefined;
    if (current && shown?.kind === "parameter-task" && changedHere.includes(current.id))
      this.scene.apply(current, shown.params);
  }

  /** The page goes away (or React unmounts it): send what is unsaved, stop timers and listeners. */
  close(): void {
    this.epoch++;
    void this.saver?.flush({ keepalive: true });
    this.stopTaking();
    this.saver = null;
    this.attemptId = null;
  }

  /** For good: also stops following the store. */
  dispose(): void {
    this.close();
    this.scene.dispose();
  }

  /** The time left on the server's clock, in ms; null without a deadline. */
  remaining(now = Date.now()): number | null {
    return remainingMs(this.state.view?.attempt.deadlineAt ?? null, this.state.clockOffsetMs, now);
  }

  private async onStale(questionId: string): Promise<void> {
    const label = this.labels([questionId]);
    this.notify(
      "warning",
      `${label} was saved from another tab or device after this page loaded it. The newer answer is shown here; ` +
        "the change you just made to it was not saved. Check the answer and change it again if you need to.",
    );
    await this.refresh(new Set([questionId]));
  }

  private async onClosed(): Promise<void> {
    await this.refresh();
  }

  private stopTaking(): void {
    this.stopWatching?.();
    this.stopWatching = null;
    this.deadline.stop();
  }

  private question(id: string | null): StudentQuestion | undefined {
    return questionOf(this.state, id);
  }

  private labels(ids: readonly string[]): string {
    return questionLabels(this.state.view?.quiz.questions ?? [], ids);
  }
}
