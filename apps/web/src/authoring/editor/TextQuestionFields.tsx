// A text question's own fields: the longest answer, notes for graders (never shown to students), and the rubric
// items the grading dashboard starts with for each placement (TextRubricItemSchema, quiz-schema quiz/question.ts).
import type { DraftIssue, QuestionInput } from "@volumevisual/quiz-schema";
import { fieldId, issuesAt, type Path } from "../draft/issues.ts";
import type { DraftQuestion } from "../question-props.ts";
import { FieldIssues } from "./FieldIssues.tsx";
import { NumberField, TextField } from "./fields.tsx";

type Text = DraftQuestion<"text">;
type Item = NonNullable<Text["rubricItems"]>[number];

export function TextQuestionFields(props: {
  question: Text;
  path: Path;
  issues: readonly DraftIssue[];
  onChange: (q: QuestionInput) => void;
}) {
  const { question: q, path, issues, onChange } = props;
  const items = q.rubricItems ?? [];
  const setItems = (next: Item[]) => {
    if (next.length > 0) onChange({ ...q, rubricItems: next });
    else {
      const { rubricItems: _, ...rest } = q;
      onChange(rest);
    }
  };
  const setItem = (i: number, patch: Partial<Item>) =>
    setItems(items.map((it, j) => (j === i ? { ...it, ...patch } : it)));
  const notesPath = [...path, "graderNotes"];
  return (
    <>
      <NumberField
        label="Longest answer (characters)"
        path={[...path, "maxLength"]}
        issues={issues}
        value={q.maxLength ?? 5000}
        min={1}
        max={20_000}
        step={1}
        onChange={(n) => onChange({ ...q, maxLength: n as number })}
      />
      <div className="vv-author-field">
        <label htmlFor={fieldId(notesPath)}>Notes for graders (never shown to students)</label>
        <textarea
          id={fieldId(notesPath)}
          rows={3}
          maxLength={10_000}
          value={q.graderNotes ?? ""}
          onChange={(e) => onChange({ ...q, graderNotes: e.target.value })}
        />
        <FieldIssues issues={issuesAt(issues, notesPath)} path={notesPath} />
      </div>
      <fieldset className="vv-author-items" id={fieldId([...path, "rubricItems"])} tabIndex={-1}>
        <legend>Rubric items the grading dashboard starts with</legend>
        <p className="vv-author-field__hint">
          Each placement of the quiz gets a copy, which its graders may then change. Negative points take away.
        </p>
        <FieldIssues issues={issuesAt(issues, [...path, "rubricItems"])} path={[...path, "rubricItems"]} />
        {items.length === 0 && <p className="vv-muted">No rubric items yet.</p>}
        <ol>
          {items.map((it, i) => {
            const at = [...path, "rubricItems", i];
            const notePath = [...at, "graderNote"];
            return (
              <li key={i} className="vv-author-item">
                <NumberField
                  label={`Points of item ${i + 1}`}
                  path={[...at, "points"]}
                  issues={issues}
                  value={it.points}
                  min={-1000}
                  max={1000}
                  onChange={(points) => setItem(i, { points: points as number })}
                />
                <TextField
                  label={`Description of item ${i + 1}`}
                  path={[...at, "description"]}
                  issues={issues}
                  value={it.description}
                  maxLength={500}
                  onChange={(description) => setItem(i, { description })}
                />
                <div className="vv-author-field">
                  <label htmlFor={fieldId(notePath)}>Note for graders on item {i + 1}</label>
                  <textarea
                    id={fieldId(notePath)}
                    rows={2}
                    maxLength={2000}
                    value={it.graderNote ?? ""}
                    onChange={(e) =>
                      setItem(i, e.target.value === "" ? { graderNote: undefined } : { graderNote: e.target.value })
                    }
                  />
                </div>
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Remove rubric item ${i + 1}`}
                  onClick={() => setItems(items.filter((_, j) => j !== i))}
                >
                  Remove
                </button>
              </li>
            );
          })}
        </ol>
        <button
          type="button"
          className="vv-button vv-button--small"
          disabled={items.length >= 30}
          onClick={() => setItems([...items, { points: 1, description: "What earns this point" }])}
        >
          + Add a rubric item
        </button>
      </fieldset>
    </>
  );
}
