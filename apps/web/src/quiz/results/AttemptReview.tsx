// A submitted attempt: before release, "submitted, waiting for grading" with the answers as
// saved (the API gives students no score before release: AttemptSummary.score and AttemptView.results are null);
// after release, the score and, per question, the points, the feedback, the rubric criteria with what was found,
// the grader's images of a rendering, and where the quiz reveals them the correct options and the explanation; per
// released question, the student's regrade requests with staff's replies and a way to ask for one
// (RegradeRequestPanel.tsx). The student's other attempts and, where attempts are left, the way to start another.
import type {
  AttemptSummary,
  QuestionResult,
  RegradeRequest,
  ReleasePolicy,
  StudentQuestion,
} from "@volumevisual/quiz-schema";
import { formatPoints } from "../../lib/format/numbers.ts";
import { formatInstant } from "../intro/format-settings.ts";
import { startBlocker } from "../intro/QuizIntro.tsx";
import { QuizNotices } from "../player/QuizNotices.tsx";
import { questionLabel } from "../state/answered.ts";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";
import { AnswerSummary } from "./AnswerSummary.tsx";
import { QuizText } from "../text/QuizText.tsx";
import { RegradeRequestPanel } from "./RegradeRequestPanel.tsx";
import { useRegradeRequests, type RequestsState } from "./use-regrade-requests.ts";
import { SurveyNotice } from "../../survey/SurveyNotice.tsx";
import { useSurveyView } from "../../survey/use-survey-view.ts";

const points = formatPoints;

function Status({ attempt, releasePolicy }: { attempt: AttemptSummary; releasePolicy: ReleasePolicy }) {
  const submitted = attempt.submittedAt ? formatInstant(attempt.submittedAt) : "";
  const how =
    attempt.submitReason === "deadline"
      ? " when its time ran out"
      : attempt.submitReason === "staff"
        ? " by your instructor"
        : "";
  if (attempt.releasedAt !== null && attempt.score !== null) {
    const percent = attempt.maxScore > 0 ? Math.round((attempt.score / attempt.maxScore) * 100) : 0;
    return (
      <div className="vv-review__status" data-state="released">
        <p className="vv-review__score">
          Score: <strong>{points(attempt.score)}</strong> of {points(attempt.maxScore)} points ({percent}%)
        </p>
        <p>
          Submitted{how} on {submitted}; scores released on {formatInstant(attempt.releasedAt)}.
        </p>
      </div>
    );
  }
  return (
    <div className="vv-review__status" data-state="waiting">
      <p className="vv-review__score">Submitted, waiting for grading</p>
      <p>
        Submitted{how} on {submitted}.{" "}
        {attempt.gradingState === "graded"
          ? "It has been graded; you will see your scores and feedback here once your instructor releases them."
          : `Choice questions are scored at once; text and rendering answers are graded by your instructor's team and the automatic grader. ${
              releasePolicy === "auto"
                ? "You will see your scores and feedback here as soon as every answer is graded."
                : "You will see your scores and feedback here once they are released."
            }`}
      </p>
    </div>
  );
}

/** The author's feedback on each option the student chose (sent only with the answer key, quiz/results.ts). */
function OptionFeedback({
  question,
  feedback,
}: {
  question: StudentQuestion;
  feedback: NonNullable<QuestionResult["optionFeedback"]>;
}) {
  const options = question.kind === "single-choice" || question.kind === "multiple-choice" ? question.options : [];
  return (
    <div className="vv-review__option-feedback" data-option-feedback={question.id}>
      <h3>{feedback.length === 1 ? "About your choice" : "About your choices"}</h3>
      <dl>
        {feedback.map((f) => (
          <div key={f.optionId} data-option={f.optionId}>
            <dt>
              <QuizText source={options.find((o) => o.id === f.optionId)?.text ?? f.optionId} inline />
            </dt>
            <dd>
              <QuizText source={f.feedback} className="vv-prose" />
            </dd>
          </div>
        ))}
      </dl>
    </div>
  );
}

function QuestionReview({
  attemptId,
  question,
  index,
  result,
  requests,
  onAsked,
}: {
  attemptId: string;
  question: StudentQuestion;
  index: number;
  result: QuestionResult | undefined;
  /** This question's regrade requests, once the results are released and they are loaded. */
  requests: RegradeRequest[] | null;
  onAsked: () => void;
}) {
  const label = questionLabel(question, index);
  const id = `review-${question.id}`;
  return (
    <article className="vv-review__question" aria-labelledby={id} data-question={question.id}>
      <header className="vv-review__qhead">
        <h2 id={id}>{label}</h2>
        <span className="vv-review__points" data-question-points={question.id}>
          {result ? `${points(result.points)} / ${points(result.maxPoints)} points` : `${question.points} points`}
        </span>
      </header>
      <details className="vv-review__prompt">
        <summary>The question</summary>
        <QuizText source={question.prompt} className="vv-prose" />
      </details>
      <AnswerSummary question={question} correct={result?.correctOptionIds ?? null} images={result?.images ?? null} />
      {result && (
        <div className="vv-review__feedback">
          {result.criteria.length > 0 && (
            <table className="vv-criteria">
              <caption className="vv-visually-hidden">Rubric for {label}</caption>
              <thead>
                <tr>
                  <th scope="col">Criterion</th>
                  <th scope="col">Points</th>
                  <th scope="col">Comment</th>
                </tr>
              </thead>
              <tbody>
                {result.criteria.map((c) => (
                  <tr key={c.id}>
                    <th scope="row">{c.label}</th>
                    <td>
                      {c.pending ? (
                        <span className="vv-criteria__pending">judged by a person, not scored yet</span>
                      ) : (
                        `${points(c.points)} / ${points(c.maxPoints)}`
                      )}
                    </td>
                    <td>{c.comment}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          )}
          {result.feedback && (
            <div className="vv-review__comment">
              <h3>Feedback</h3>
              <QuizText source={result.feedback} className="vv-prose" />
            </div>
          )}
          {result.explanation && (
            <div className="vv-review__explanation">
              <h3>Explanation</h3>
              <QuizText source={result.explanation} className="vv-prose" />
            </div>
          )}
          {result.optionFeedback && result.optionFeedback.length > 0 && (
            <OptionFeedback question={question} feedback={result.optionFeedback} />
          )}
          {requests && (
            <RegradeRequestPanel
              attemptId={attemptId}
              question={question}
              label={label}
              criteria={result.criteria}
              requests={requests}
              onAsked={onAsked}
            />
          )}
        </div>
      )}
    </article>
  );
}

export function AttemptReview() {
  const view = useQuiz((s) => s.view);
  const placement = useQuiz((s) => s.placement);
  const starting = useQuiz((s) => s.starting);
  const session = useQuizSession();
  const regrade = useRegradeRequests(view?.attempt.id ?? "", (view?.results ?? null) !== null);
  const survey = useSurveyView(placement && placement.me !== undefined ? placement.id : null).state;
  if (!view) return null;
  const { attempt, quiz, results } = view;
  const byQuestion = new Map(results?.questions.map((r) => [r.questionId, r]) ?? []);
  const requestsOf = (questionId: string) =>
    regrade.state.status === "ready" ? regrade.state.requests.filter((r) => r.questionId === questionId) : null;
  const attempts = placement?.me?.attempts ?? [];
  const blocker = placement ? startBlocker(placement) : "";
  return (
    <main id="main" className="vv-page vv-quiz-page vv-review">
      <h1>
        {quiz.title}: attempt {attempt.number}
      </h1>
      <QuizNotices />
      <Status attempt={attempt} releasePolicy={placement?.settings.releasePolicy ?? "hold"} />
      {placement && (
        <SurveyNotice placementId={placement.id} view={survey.status === "ready" ? survey.view : null} where="review" />
      )}
      <div className="vv-review__actions">
        {attempt.releasedAt === null && (
          <button type="button" className="vv-button" onClick={() => void session.review(attempt.id)}>
            Check for scores
          </button>
        )}
        {attempts.length > 1 && (
          <label>
            Attempt{" "}
            <select value={attempt.id} onChange={(e) => void session.review(e.target.value)}>
              {attempts.map((a) => (
                <option key={a.id} value={a.id}>
                  {a.number} ({a.status === "in_progress" ? "running" : a.releasedAt ? "scores released" : "submitted"})
                </option>
              ))}
            </select>
          </label>
        )}
        {placement && !blocker && (
          <button
            type="button"
            className="vv-button vv-button--primary"
            disabled={starting}
            onClick={() => void session.start()}
          >
            {attempts.some((a) => a.status === "in_progress") ? "Resume the running attempt" : "Start another attempt"}
          </button>
        )}
      </div>
      <RequestsNotice state={regrade.state} onRetry={regrade.reload} />
      <div className="vv-review__questions">
        {quiz.questions.map((q, i) => (
          <QuestionReview
            key={q.id}
            attemptId={attempt.id}
            question={q}
            index={i}
            result={byQuestion.get(q.id)}
            requests={requestsOf(q.id)}
            onAsked={regrade.reload}
          />
        ))}
      </div>
    </main>
  );
}

/** A failed load of the regrade requests, said once above the questions; the results stay readable. */
function RequestsNotice({ state, onRetry }: { state: RequestsState; onRetry: () => void }) {
  if (state.status !== "error") return null;
  return (
    <p className="vv-notice vv-notice--error" role="alert">
      Your regrade requests could not be loaded: {state.message}{" "}
      <button type="button" className="vv-button vv-button--small" onClick={onRetry}>
        Try again
      </button>
    </p>
  );
}
