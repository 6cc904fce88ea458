// What the student answered, read-only: the options with their choice (and, when revealed after release, the
// correct ones), the text, or for a rendering the grader's images once released (a server-rendered picture of the
// saved rendering parameters before that, or where the grader kept none, at the size it is shown:
// AnswerRenderings.tsx).
import { taskMode, type GradedImages, type StudentQuestion } from "@volumevisual/quiz-schema";
import { referenceImageUrl } from "../api/quiz-api.ts";
import { useQuiz } from "../state/quiz-slice.ts";
import { AnswerRenderings } from "./AnswerRenderings.tsx";
import { GradedImagesView } from "./GradedImagesView.tsx";
import { QuizText } from "../text/QuizText.tsx";

export function AnswerSummary({
  question,
  correct,
  images = null,
}: {
  question: StudentQuestion;
  correct: string[] | null;
  images?: GradedImages | null;
}) {
  const value = useQuiz((s) => s.answers[question.id]);
  const attemptId = useQuiz((s) => s.view?.attempt.id ?? "");
  if (question.kind === "single-choice" || question.kind === "multiple-choice") {
    const chosen = new Set(
      value?.kind === "single-choice"
        ? value.optionId === null
          ? []
          : [value.optionId]
        : value?.kind === "multiple-choice"
          ? value.optionIds
          : [],
    );
    return (
      <div className="vv-review__answer">
        <h3>Your answer</h3>
        {chosen.size === 0 && <p>No option chosen.</p>}
        <ul className="vv-review__options">
          {question.options.map((o) => {
            const mine = chosen.has(o.id);
            const right = correct?.includes(o.id) ?? null;
            const marks = [mine ? "your choice" : null, right ? "correct" : null].filter(Boolean).join(", ");
            return (
              <li key={o.id} data-chosen={mine} data-correct={right ?? undefined}>
                <span aria-hidden="true">{mine ? "☑" : "☐"}</span> <QuizText source={o.text} inline />
                {marks && <span className="vv-review__mark"> ({marks})</span>}
              </li>
            );
          })}
        </ul>
      </div>
    );
  }
  if (question.kind === "text") {
    const text = value?.kind === "text" ? value.text : "";
    return (
      <div className="vv-review__answer">
        <h3>Your answer</h3>
        {text.trim() ? <p className="vv-review__text">{text}</p> : <p>No answer.</p>}
      </div>
    );
  }
  if (images)
    return (
      <div className="vv-review__answer">
        <h3>Your answer, as the grader rendered it</h3>
        <GradedImagesView images={images} />
      </div>
    );
  const params = value?.kind === "parameter-task" ? value.params : null;
  // The mode the task is worked in, not the reference image's (quiz-schema quiz/task-mode.ts).
  const mode = taskMode(question);
  return (
    <div className="vv-review__answer">
      <h3>Your answer</h3>
      {params ? (
        <AnswerRenderings
          params={params}
          mode={mode}
          referenceUrl={
            question.referenceImage !== "none" ? (size) => referenceImageUrl(attemptId, question.id, size) : null
          }
          alt={`Your rendering (${mode === "ir" ? "isosurface" : "direct volume rendering"})`}
          caption="Your rendering"
          lazy
        />
      ) : (
        <p>No rendering parameters were saved (the question kept its starting state).</p>
      )}
    </div>
  );
}
