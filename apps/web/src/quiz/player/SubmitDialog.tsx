// Submit with confirmation: a modal dialog (the browser's <dialog>: focus moves in and stays,
// Escape closes) that lists the questions not answered yet, each a way back to it, and says what submitting means.
import type { StudentQuestion } from "@volumevisual/quiz-schema";
import { useEffect, useId, useRef } from "react";
import { questionLabel, unansweredQuestions } from "../state/answered.ts";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";

const NONE: StudentQuestion[] = [];

export function SubmitDialog({ onClose }: { onClose: () => void }) {
  const ref = useRef<HTMLDialogElement>(null);
  const titleId = useId();
  const session = useQuizSession();
  const questions = useQuiz((s) => s.view?.quiz.questions ?? NONE);
  const answers = useQuiz((s) => s.answers);
  const save = useQuiz((s) => s.save);
  const missing = unansweredQuestions(questions, answers);

  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);

  const goTo = (id: string) => {
    onClose();
    session.goTo(id);
  };

  return (
    <dialog ref={ref} className="vv-dialog" aria-labelledby={titleId} onClose={onClose}>
      <h2 id={titleId}>Submit your attempt?</h2>
      {missing.length === 0 ? (
        <p>Every question is answered.</p>
      ) : (
        <>
          <p>{missing.length === 1 ? "One question is" : `${missing.length} questions are`} not answered yet:</p>
          <ul className="vv-dialog__missing" aria-label="Questions not answered">
            {missing.map(({ question, index }) => (
              <li key={question.id}>
                <button type="button" className="vv-linklike" onClick={() => goTo(question.id)}>
                  {questionLabel(question, index)}
                </button>
              </li>
            ))}
          </ul>
        </>
      )}
      {save.kind !== "saved" && save.kind !== "closed" && (
        <p className="vv-dialog__note">
          Some changes are not saved yet; they are sent before the attempt is submitted.
        </p>
      )}
      <p>After you submit, you cannot change your answers.</p>
      <div className="vv-dialog__buttons">
        <button type="button" className="vv-button" autoFocus onClick={onClose}>
          Keep working
        </button>
        <button
          type="button"
          className="vv-button vv-button--primary"
          onClick={() => {
            onClose();
            void session.submit("student");
          }}
        >
          Submit now
        </button>
      </div>
    </dialog>
  );
}
