// The open question's fields: those every kind has (id, title, points, prompt, explanation, author's note), then
// its kind's own: options for choice questions (ChoiceOptions.tsx), answer length and rubric items for text
// (TextQuestionFields.tsx), and for a parameter task the parameter task editor (parameter-task/), which gets the
// question, a change handler and its issues (question-props.ts).
import type { DraftIssue, QuestionInput } from "@volumevisual/quiz-schema";
import { issuesUnder } from "../draft/issues.ts";
import { kindLabel } from "../draft/starters.ts";
import { ParameterTaskEditor } from "../parameter-task/ParameterTaskEditor.tsx";
import { ChoiceOptions } from "./ChoiceOptions.tsx";
import { MarkdownField, NumberField, TextField } from "./fields.tsx";
import { TextQuestionFields } from "./TextQuestionFields.tsx";

export function QuestionEditor(props: {
  quizId: string;
  index: number;
  question: QuestionInput;
  issues: readonly DraftIssue[];
  onChange: (q: QuestionInput) => void;
}) {
  const { quizId, index, question: q, issues, onChange } = props;
  const path = ["questions", index] as const;
  return (
    <section className="vv-author-card" aria-labelledby="question-heading">
      <h2 id="question-heading">
        Question {index + 1} <span className="vv-muted">({kindLabel(q.kind)})</span>
      </h2>
      <div className="vv-author-row">
        <TextField
          label="Id (answers are stored under it)"
          className="vv-author-field--id"
          path={[...path, "id"]}
          issues={issues}
          value={q.id}
          maxLength={64}
          onChange={(id) => onChange({ ...q, id })}
        />
        <TextField
          label="Title in the navigation (optional, e.g. Q6)"
          path={[...path, "title"]}
          issues={issues}
          value={q.title}
          maxLength={80}
          onChange={(title) => {
            const { title: _, ...rest } = q;
            onChange(title === "" ? rest : { ...q, title });
          }}
        />
        <NumberField
          label="Points"
          path={[...path, "points"]}
          issues={issues}
          value={q.points}
          min={0}
          max={1000}
          onChange={(points) => onChange({ ...q, points: points as number })}
        />
      </div>
      <MarkdownField
        label="Prompt"
        path={[...path, "prompt"]}
        issues={issues}
        value={q.prompt}
        rows={5}
        maxLength={10_000}
        onChange={(prompt) => onChange({ ...q, prompt })}
      />
      {q.kind === "single-choice" || q.kind === "multiple-choice" ? (
        <ChoiceOptions question={q} path={path} issues={issues} onChange={onChange} />
      ) : q.kind === "text" ? (
        <TextQuestionFields question={q} path={path} issues={issues} onChange={onChange} />
      ) : (
        <ParameterTaskEditor quizId={quizId} question={q} onChange={onChange} issues={issuesUnder(issues, path)} />
      )}
      <MarkdownField
        label="Explanation (shown with the score after release)"
        path={[...path, "explanation"]}
        issues={issues}
        value={q.explanation}
        rows={3}
        maxLength={10_000}
        onChange={(explanation) => {
          const { explanation: _, ...rest } = q;
          onChange(explanation === "" ? rest : { ...q, explanation });
        }}
      />
      <MarkdownField
        label="Author's note (instructors and TAs only: where it comes from, what was adapted)"
        path={[...path, "authorNote"]}
        issues={issues}
        value={q.authorNote}
        rows={2}
        maxLength={10_000}
        onChange={(authorNote) => {
          const { authorNote: _, ...rest } = q;
          onChange(authorNote === "" ? rest : { ...q, authorNote });
        }}
      />
    </section>
  );
}
