// The answer to a question, by kind: radio buttons, checkboxes, a text box, or, for a parameter task, the
// rendering panel itself (its parameters are the answer, saved with every change). Every change goes to the
// session, which saves it; there is no Save button.
import type {
  ControlGroup,
  StudentMultipleChoice,
  StudentParameterTask,
  StudentQuestion,
  StudentSingleChoice,
  StudentTextQuestion,
} from "@volumevisual/quiz-schema";
import { useId } from "react";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";
import { QuizText } from "../text/QuizText.tsx";

export function AnswerInput({ question }: { question: StudentQuestion }) {
  switch (question.kind) {
    case "single-choice":
      return <SingleChoice question={question} />;
    case "multiple-choice":
      return <MultipleChoice question={question} />;
    case "text":
      return <TextAnswer question={question} />;
    case "parameter-task":
      return <ParameterAnswer question={question} />;
  }
}

function SingleChoice({ question }: { question: StudentSingleChoice }) {
  const session = useQuizSession();
  const name = useId();
  const value = useQuiz((s) => s.answers[question.id]);
  const chosen = value?.kind === "single-choice" ? value.optionId : null;
  const locked = useQuiz((s) => s.submitting !== null);
  return (
    <fieldset className="vv-answer vv-answer--choice" disabled={locked}>
      <legend>Your answer (choose one)</legend>
      {question.options.map((o) => (
        <label key={o.id} className="vv-answer__option">
          <input
            type="radio"
            name={name}
            value={o.id}
            checked={chosen === o.id}
            onChange={() => session.answer(question.id, { kind: "single-choice", optionId: o.id })}
          />
          <QuizText source={o.text} className="vv-answer__option-text" inline />
        </label>
      ))}
      {chosen !== null && (
        <button
          type="button"
          className="vv-button vv-button--small vv-button--ghost"
          onClick={() => session.answer(question.id, { kind: "single-choice", optionId: null })}
        >
          Clear my choice
        </button>
      )}
    </fieldset>
  );
}

const CREDIT_HINT: Record<StudentMultipleChoice["partialCredit"], string> = {
  "all-or-nothing": "Points only for exactly the right set of options.",
  "right-minus-wrong": "Each right option earns part of the points; each wrong one takes part away.",
  "per-option": "Each option counts: choosing it when it is right, or leaving it when it is wrong.",
};

function MultipleChoice({ question }: { question: StudentMultipleChoice }) {
  const session = useQuizSession();
  const hintId = useId();
  const value = useQuiz((s) => s.answers[question.id]);
  const chosen = value?.kind === "multiple-choice" ? value.optionIds : [];
  const locked = useQuiz((s) => s.submitting !== null);
  const toggle = (id: string, on: boolean) => {
    const next = on ? [...chosen.filter((c) => c !== id), id] : chosen.filter((c) => c !== id);
    // The options' own order, so that the same choice is always the same answer.
    const order = question.options.map((o) => o.id);
    next.sort((a, b) => order.indexOf(a) - order.indexOf(b));
    session.answer(question.id, { kind: "multiple-choice", optionIds: next });
  };
  return (
    <fieldset className="vv-answer vv-answer--choice" disabled={locked} aria-describedby={hintId}>
      <legend>Your answer (choose all that apply)</legend>
      <p id={hintId} className="vv-answer__hint">
        {CREDIT_HINT[question.partialCredit]}
      </p>
      {question.options.map((o) => (
        <label key={o.id} className="vv-answer__option">
          <input
            type="checkbox"
            value={o.id}
            checked={chosen.includes(o.id)}
            onChange={(e) => toggle(o.id, e.target.checked)}
          />
          <QuizText source={o.text} className="vv-answer__option-text" inline />
        </label>
      ))}
    </fieldset>
  );
}

function TextAnswer({ question }: { question: StudentTextQuestion }) {
  const session = useQuizSession();
  const id = useId();
  const countId = useId();
  const value = useQuiz((s) => s.answers[question.id]);
  const text = value?.kind === "text" ? value.text : "";
  const locked = useQuiz((s) => s.submitting !== null);
  const near = text.length > question.maxLength * 0.9;
  return (
    <div className="vv-answer vv-answer--text">
      <label htmlFor={id}>Your answer</label>
      <textarea
        id={id}
        value={text}
        maxLength={question.maxLength}
        rows={8}
        disabled={locked}
        aria-describedby={countId}
        onChange={(e) => session.answer(question.id, { kind: "text", text: e.target.value })}
      />
      <p id={countId} className="vv-answer__hint" aria-live={near ? "polite" : "off"}>
        {text.length} of {question.maxLength} characters
      </p>
    </div>
  );
}

const GROUP_NAMES: Record<ControlGroup, string> = {
  transferFunction: "the transfer function editor and color picker",
  cutting: "the cutting planes",
  lighting: "the lighting parameters",
  viewing: "the viewing parameters (rotate, move, zoom)",
  samplingRate: "the sampling rate",
  isovalue: "the isovalue",
  axes: "the axes",
};

function ParameterAnswer({ question }: { question: StudentParameterTask }) {
  const answered = useQuiz((s) => s.answers[question.id] !== undefined);
  const enabled = (Object.keys(GROUP_NAMES) as ControlGroup[]).filter((g) => question.scene.controls[g]);
  const locked = (Object.keys(GROUP_NAMES) as ControlGroup[]).filter((g) => !question.scene.controls[g]);
  return (
    <div className="vv-answer vv-answer--parameters">
      <h3>Your answer</h3>
      <p>
        Your answer is the rendering on the left: the parameters you set there are saved with every change, and a grader
        renders exactly them again.{" "}
        {answered ? "Your latest settings are saved." : "You have not changed anything yet."}
      </p>
      <p>
        You can use {list(enabled.map((g) => GROUP_NAMES[g]))}.
        {locked.length > 0 && <> Not in this question: {list(locked.map((g) => GROUP_NAMES[g]))}.</>} Reset All (in the
        control panel) goes back to where this question starts.
      </p>
    </div>
  );
}

function list(items: string[]): string {
  if (items.length <= 1) return items.join("");
  return `${items.slice(0, -1).join(", ")} and ${items[items.length - 1]}`;
}
