// Asking for a regrade's preview (POST /api/placements/:id/regrades): one question or every question the grader
// can score again (choice questions and rendering tasks; a person scores text answers), with the quiz's current
// rubrics and keys, and a reason that goes into each changed score's history.
import type { Quiz } from "@volumevisual/quiz-schema";
import { type FormEvent, useId, useState } from "react";

export function RegradeForm(props: {
  quiz: Quiz;
  busy: boolean;
  onPreview: (request: { questionId?: string; reason: string }) => void;
}) {
  const [questionId, setQuestionId] = useState("");
  const [reason, setReason] = useState("");
  const questionField = useId();
  const reasonField = useId();
  const regradable = props.quiz.questions.filter((q) => q.kind !== "text");

  function submit(e: FormEvent) {
    e.preventDefault();
    props.onPreview({ ...(questionId && { questionId }), reason: reason.trim() });
  }

  return (
    <form className="vv-admin__form vv-admin__inline" onSubmit={submit} aria-label="Preview a regrade">
      <label htmlFor={questionField}>
        Question
        <select id={questionField} value={questionId} onChange={(e) => setQuestionId(e.target.value)}>
          <option value="">Every question the grader scores</option>
          {regradable.map((q) => (
            <option key={q.id} value={q.id}>
              {q.title ?? q.id}
            </option>
          ))}
        </select>
      </label>
      <label htmlFor={reasonField}>
        Reason
        <input
          id={reasonField}
          type="text"
          maxLength={500}
          value={reason}
          placeholder="e.g. the target color of the bone was corrected"
          onChange={(e) => setReason(e.target.value)}
        />
      </label>
      <button type="submit" className="vv-button" disabled={props.busy}>
        Preview regrade
      </button>
    </form>
  );
}
