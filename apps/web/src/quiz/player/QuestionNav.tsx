// Every question of the attempt in its order, each marked answered or not; the current one is
// aria-current. Plain buttons in a list, so Tab and Enter are all a keyboard needs.
import type { StudentQuestion } from "@volumevisual/quiz-schema";
import { isAnswered, questionLabel } from "../state/answered.ts";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";

const NONE: StudentQuestion[] = [];

export function AnsweredCount() {
  const questions = useQuiz((s) => s.view?.quiz.questions ?? NONE);
  const answers = useQuiz((s) => s.answers);
  const answered = questions.filter((q) => isAnswered(answers[q.id])).length;
  return (
    <span className="vv-qnav__count">
      {answered} of {questions.length} answered
    </span>
  );
}

export function QuestionNav() {
  const questions = useQuiz((s) => s.view?.quiz.questions ?? NONE);
  const answers = useQuiz((s) => s.answers);
  const current = useQuiz((s) => s.currentId);
  const session = useQuizSession();
  return (
    <nav className="vv-qnav" aria-label="Questions">
      <ol className="vv-qnav__list">
        {questions.map((q, i) => {
          const done = isAnswered(answers[q.id]);
          const label = questionLabel(q, i);
          return (
            <li key={q.id}>
              <button
                type="button"
                className="vv-qnav__item"
                data-answered={done}
                aria-current={q.id === current ? "step" : undefined}
                aria-label={`${label}, ${done ? "answered" : "not answered"}`}
                title={`${label}: ${done ? "answered" : "not answered"}`}
                onClick={() => session.goTo(q.id)}
              >
                <span className="vv-qnav__mark" aria-hidden="true" />
                {label.replace(/^Question /, "")}
              </button>
            </li>
          );
        })}
      </ol>
    </nav>
  );
}
