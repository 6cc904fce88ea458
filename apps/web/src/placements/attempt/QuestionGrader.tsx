// One question of an attempt as staff grade it: the score so far, the question, the answer (the grader's images
// for a parameter task), what the grader says about it, the notes for graders, the score form and its history.
import type { AnswerValue, Question, QuestionScore } from "@volumevisual/quiz-schema";
import { QuizText } from "../../quiz/text/QuizText.tsx";
import { AnswerView } from "./AnswerView.tsx";
import { graderState, scoreSummary } from "./grader-state.ts";
import { GraderStatus } from "./GraderStatus.tsx";
import { ScoreForm } from "./ScoreForm.tsx";
import { ScoreHistory } from "./ScoreHistory.tsx";

export function QuestionGrader(props: {
  attemptId: string;
  question: Question;
  answer: AnswerValue | null;
  score: QuestionScore | undefined;
  submitted: boolean;
  onSaved: (score: QuestionScore) => void;
  onRetried: () => void;
  /** The variant of a parameter task this attempt got (StaffAttemptView.variants), if it has variants. */
  variantId?: string | undefined;
}) {
  const { question: q, score } = props;
  const state = graderState(score);
  const label = q.title ?? q.id;
  const version = `${score?.status}/${score?.points}/${score?.gradedAt}/${score?.job?.state}`;
  return (
    <article className="vv-admin__question" aria-labelledby={`grade-${q.id}`} data-question={q.id}>
      <header className="vv-review__qhead">
        <h4 id={`grade-${q.id}`}>
          {label} <span className="vv-muted">({q.kind})</span>
        </h4>
        <span className="vv-review__points" data-score-status={score?.status}>
          {scoreSummary(score)}
        </span>
      </header>
      {props.variantId !== undefined && (
        <p className="vv-admin__variant" data-variant={props.variantId}>
          Variant <strong>{props.variantId}</strong>: this student&rsquo;s prompt, reference and rubric.
        </p>
      )}
      <details>
        <summary>The question</summary>
        <QuizText source={q.prompt} className="vv-prose" />
      </details>
      {state && <GraderStatus state={state} onRetried={props.onRetried} />}
      <AnswerView attemptId={props.attemptId} question={q} value={props.answer} images={score?.images ?? null} />
      {q.kind === "text" && q.graderNotes && (
        <details className="vv-admin__notes">
          <summary>Notes for graders</summary>
          <QuizText source={q.graderNotes} className="vv-prose" />
        </details>
      )}
      <ScoreForm
        attemptId={props.attemptId}
        question={q}
        score={score}
        submitted={props.submitted}
        onSaved={props.onSaved}
      />
      {score && <ScoreHistory attemptId={props.attemptId} questionId={q.id} label={label} version={version} />}
    </article>
  );
}
