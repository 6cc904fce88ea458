// The Q&A panel (paper Figure 5: it takes the IR panel's place): the question, its images, the answer (with what a
// parameter task is graded on), and the way to the previous and next question. Moving to another question puts the
// keyboard focus on its heading, so a screen reader reads the new question.
import type { StudentQuestion } from "@volumevisual/quiz-schema";
import { useEffect, useId, useRef } from "react";
import { QuizText } from "../text/QuizText.tsx";
import { isAnswered, questionLabel } from "../state/answered.ts";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";
import { AnswerInput } from "./AnswerInput.tsx";
import { GradedAspects } from "./GradedAspects.tsx";
import { QuestionImages } from "./QuestionImages.tsx";

export function QaPanel({ question }: { question: StudentQuestion }) {
  const session = useQuizSession();
  const questions = useQuiz((s) => s.view?.quiz.questions);
  const attemptId = useQuiz((s) => s.view?.attempt.id ?? "");
  const answered = useQuiz((s) => isAnswered(s.answers[question.id]));
  const titleId = useId();
  const heading = useRef<HTMLHeadingElement>(null);
  const shown = useRef<string | null>(null);
  const index = questions?.findIndex((q) => q.id === question.id) ?? 0;
  const count = questions?.length ?? 0;

  useEffect(() => {
    // Not on the first question shown: the page has just loaded and the focus belongs where the browser put it.
    if (shown.current !== null && shown.current !== question.id) heading.current?.focus();
    shown.current = question.id;
  }, [question.id]);

  return (
    <section className="vv-qa" aria-labelledby={titleId} data-question={question.id}>
      <header className="vv-qa__bar">
        <h2 id={titleId} ref={heading} tabIndex={-1} className="vv-qa__title">
          {questionLabel(question, index)}
          <span className="vv-visually-hidden">{`, question ${index + 1} of ${count}`}</span>
        </h2>
        <span className="vv-qa__points">{question.points} points</span>
        <span className="vv-qa__state" data-answered={answered}>
          {answered ? "Answered" : "Not answered"}
        </span>
      </header>
      <div className="vv-qa__body">
        <QuizText source={question.prompt} className="vv-qa__prompt vv-prose" />
        <QuestionImages question={question} attemptId={attemptId} />
        <AnswerInput question={question} />
        {question.kind === "parameter-task" && <GradedAspects aspects={question.gradedAspects} />}
      </div>
      <footer className="vv-qa__footer">
        <button type="button" className="vv-button" disabled={index <= 0} onClick={() => session.step(-1)}>
          ← Previous
        </button>
        <span className="vv-qa__position" aria-hidden="true">
          {index + 1} / {count}
        </span>
        <button type="button" className="vv-button" disabled={index >= count - 1} onClick={() => session.step(1)}>
          Next →
        </button>
      </footer>
    </section>
  );
}
