// One attempt as staff review it (GET /api/attempts/:id/review: the full quiz with keys and rubrics, the answers,
// and the scores), one QuestionGrader per question: the automatic grader's state and images, and a form to score
// by hand (PUT /api/attempts/:id/scores/:questionId). While the grader works on the attempt it is refreshed
// (attempt/use-attempt-review.ts), and the attempts list is told when the grader is done.
import type { StaffAttempt } from "@volumevisual/quiz-schema";
import { useEffect, useRef } from "react";
import { QuestionGrader } from "./attempt/QuestionGrader.tsx";
import { useAttemptReview } from "./attempt/use-attempt-review.ts";

export function AttemptGrader(props: { attempt: StaffAttempt; onChanged: () => void; onClose: () => void }) {
  const { review, error, reload, replaceScore, busy } = useAttemptReview(props.attempt.id);
  const wasBusy = useRef(false);
  const { onChanged } = props;

  useEffect(() => {
    // The grader finished the last of its jobs: the attempt's total and grading state may have changed.
    if (wasBusy.current && !busy) onChanged();
    wasBusy.current = busy;
  }, [busy, onChanged]);

  const name = props.attempt.student.displayName;
  const submitted = props.attempt.status === "submitted";
  return (
    <section className="vv-admin__grader" aria-labelledby="grader-heading">
      <header className="vv-admin__grader-head">
        <h3 id="grader-heading">
          {name}, attempt {props.attempt.number}
        </h3>
        <button type="button" className="vv-button vv-button--small" onClick={props.onClose}>
          Close
        </button>
      </header>
      {error && <p role="alert">{error}</p>}
      {!review && !error && <p role="status">Loading the attempt…</p>}
      {review && !submitted && (
        <p className="vv-muted">This attempt is still running; it can be scored once it is submitted.</p>
      )}
      {review?.quiz.questions.map((q) => (
        <QuestionGrader
          key={q.id}
          attemptId={props.attempt.id}
          question={q}
          answer={review.answers.find((a) => a.questionId === q.id)?.value ?? null}
          variantId={review.variants[q.id]}
          score={review.scores.find((s) => s.questionId === q.id)}
          submitted={submitted}
          onSaved={(score) => {
            replaceScore(score);
            void reload();
            onChanged();
          }}
          onRetried={() => void reload()}
        />
      ))}
    </section>
  );
}
