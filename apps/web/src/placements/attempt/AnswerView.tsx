// A student's answer as staff review it: the options chosen (and the correct ones), the text, or for a parameter
// task the grader's three images. Until the grader has rendered the answer, the server renders the saved
// parameters instead (the /api/render image the study component uses without WebGL2, at the size it is shown:
// quiz/results/AnswerRenderings.tsx), said so in its caption.
import {
  taskMode,
  type AnswerValue,
  type GradedImages,
  type ParameterTask,
  type Question,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { referenceImageUrl } from "../../quiz/api/quiz-api.ts";
import { AnswerRenderings } from "../../quiz/results/AnswerRenderings.tsx";
import { GradedImagesView } from "../../quiz/results/GradedImagesView.tsx";
import { QuizText } from "../../quiz/text/QuizText.tsx";

function ServerRendering(props: { attemptId: string; question: ParameterTask; params: RenderParams }) {
  const q = props.question;
  // The mode the task is worked in, not the reference image's (Q12 and Q18 show an IR reference of a DVR task).
  const mode = taskMode(q);
  return (
    <>
      <p className="vv-muted">
        The grader has no images of this answer yet; until it has, the server renders the saved parameters.
      </p>
      <AnswerRenderings
        params={props.params}
        mode={mode}
        referenceUrl={q.referenceImage !== "none" ? (size) => referenceImageUrl(props.attemptId, q.id, size) : null}
        alt="The student's rendering"
        caption={`The student's rendering (${mode.toUpperCase()}), rendered by the server, not the grader`}
      />
    </>
  );
}

export function AnswerView(props: {
  attemptId: string;
  question: Question;
  value: AnswerValue | null;
  images: GradedImages | null;
}) {
  const { question, value } = props;
  if (question.kind === "parameter-task" && props.images) return <GradedImagesView images={props.images} />;
  if (!value) return <p className="vv-muted">No answer was saved.</p>;
  switch (value.kind) {
    case "text":
      return value.text.trim() ? <p className="vv-review__text">{value.text}</p> : <p className="vv-muted">Empty.</p>;
    case "single-choice":
    case "multiple-choice": {
      if (question.kind !== "single-choice" && question.kind !== "multiple-choice") return null;
      const chosen = value.kind === "single-choice" ? (value.optionId ? [value.optionId] : []) : value.optionIds;
      const correct = question.kind === "single-choice" ? [question.correct] : question.correct;
      return (
        <ul className="vv-review__options">
          {question.options.map((o) => (
            <li key={o.id} data-correct={correct.includes(o.id)}>
              <span aria-hidden="true">{chosen.includes(o.id) ? "☑" : "☐"}</span> <QuizText source={o.text} inline />
              <span className="vv-review__mark">
                {[chosen.includes(o.id) ? "chosen" : null, correct.includes(o.id) ? "correct" : null]
                  .filter(Boolean)
                  .map((m) => ` (${m})`)
                  .join("")}
              </span>
            </li>
          ))}
        </ul>
      );
    }
    case "parameter-task":
      if (question.kind !== "parameter-task") return null;
      return <ServerRendering attemptId={props.attemptId} question={question} params={value.params} />;
  }
}
