// A choice question's own fields: its options (text, feedback a student who chose it reads after release, which
// ones are correct; add, remove, reorder), the partial-credit rule of a multiple-choice question in words, and
// whether its options are shuffled. Renaming an option's id renames it among the correct ones too.
import type { DraftIssue, PartialCredit, QuestionInput } from "@volumevisual/quiz-schema";
import { fieldId, issuesAt, type Path } from "../draft/issues.ts";
import {
  addOption,
  correctIds,
  moveOption,
  removeOption,
  setCorrect,
  setShuffle,
  updateOption,
  type ChoiceQuestion,
} from "../draft/choice-edits.ts";
import { FieldIssues } from "./FieldIssues.tsx";
import { MarkdownField, TextField } from "./fields.tsx";

/** The partial-credit rules in words (PartialCreditSchema's doc comment, packages/quiz-schema quiz/question.ts). */
export const PARTIAL_CREDIT: readonly { rule: PartialCredit; label: string; explain: string }[] = [
  {
    rule: "all-or-nothing",
    label: "All or nothing",
    explain: "Full points only for exactly the correct set of options; anything else earns none.",
  },
  {
    rule: "right-minus-wrong",
    label: "Right minus wrong",
    explain:
      "Each correct option chosen earns its share of the points (points ÷ correct options), each wrong one chosen " +
      "takes away its share (points ÷ wrong options); never below zero. Canvas calls this partial credit.",
  },
  {
    rule: "per-option",
    label: "Per option",
    explain:
      "Each option is a true/false judgement: choosing a correct one or leaving a wrong one is right; the score is " +
      "the share of options judged right.",
  },
];

export function ChoiceOptions(props: {
  question: ChoiceQuestion;
  path: Path;
  issues: readonly DraftIssue[];
  onChange: (q: QuestionInput) => void;
}) {
  const { question: q, path, issues, onChange } = props;
  const multiple = q.kind === "multiple-choice";
  const correct = correctIds(q);
  const isCorrect = (id: string) => correct.includes(id);
  const correctIssues = issuesAt(issues, [...path, "correct"], true);
  const optionsIssues = issuesAt(issues, [...path, "options"]);
  const shuffle = q.shuffleOptions === undefined ? "inherit" : q.shuffleOptions ? "on" : "off";

  return (
    <>
      <fieldset className="vv-author-options" id={fieldId([...path, "options"])} tabIndex={-1}>
        <legend>Options ({multiple ? "check every correct one" : "choose the correct one"})</legend>
        <FieldIssues issues={[...optionsIssues, ...correctIssues]} path={[...path, "correct"]} />
        <ol>
          {q.options.map((o, i) => {
            const at = [...path, "options", i];
            const name = `option ${i + 1}`;
            return (
              <li key={i} className="vv-author-option" data-correct={isCorrect(o.id) || undefined}>
                <div className="vv-author-option__head">
                  <label className="vv-author-check">
                    <input
                      type={multiple ? "checkbox" : "radio"}
                      name={fieldId([...path, "correct"])}
                      checked={isCorrect(o.id)}
                      onChange={(e) => onChange(setCorrect(q, o.id, e.target.checked))}
                    />
                    <span>Correct</span>
                  </label>
                  <TextField
                    label={`Id of ${name}`}
                    className="vv-author-field--id"
                    path={[...at, "id"]}
                    issues={issues}
                    value={o.id}
                    maxLength={64}
                    onChange={(id) => onChange(updateOption(q, i, { id }))}
                  />
                  <span className="vv-author-option__tools">
                    <button
                      type="button"
                      className="vv-button vv-button--small vv-button--ghost"
                      aria-label={`Move ${name} up`}
                      disabled={i === 0}
                      onClick={() => onChange(moveOption(q, i, i - 1))}
                    >
                      ↑
                    </button>
                    <button
                      type="button"
                      className="vv-button vv-button--small vv-button--ghost"
                      aria-label={`Move ${name} down`}
                      disabled={i === q.options.length - 1}
                      onClick={() => onChange(moveOption(q, i, i + 1))}
                    >
                      ↓
                    </button>
                    <button
                      type="button"
                      className="vv-button vv-button--small vv-button--ghost"
                      aria-label={`Remove ${name}`}
                      onClick={() => onChange(removeOption(q, i))}
                    >
                      Remove
                    </button>
                  </span>
                </div>
                <MarkdownField
                  label={`Text of ${name}`}
                  path={[...at, "text"]}
                  issues={issues}
                  value={o.text}
                  rows={2}
                  maxLength={2000}
                  onChange={(text) => onChange(updateOption(q, i, { text }))}
                />
                <MarkdownField
                  label={`Feedback on ${name} (a student who chose it reads this after release)`}
                  path={[...at, "feedback"]}
                  issues={issues}
                  value={o.feedback}
                  rows={2}
                  maxLength={2000}
                  onChange={(feedback) =>
                    onChange(updateOption(q, i, { feedback: feedback === "" ? undefined : feedback }))
                  }
                />
              </li>
            );
          })}
        </ol>
        <button
          type="button"
          className="vv-button vv-button--small"
          disabled={q.options.length >= 26}
          onClick={() => onChange(addOption(q))}
        >
          + Add an option
        </button>
      </fieldset>

      {q.kind === "multiple-choice" && (
        <fieldset className="vv-author-field" id={fieldId([...path, "partialCredit"])} tabIndex={-1}>
          <legend>How an answer earns points</legend>
          {PARTIAL_CREDIT.map((p) => (
            <label key={p.rule} className="vv-author-radio">
              <input
                type="radio"
                name={fieldId([...path, "partialCredit"])}
                checked={(q.partialCredit ?? "right-minus-wrong") === p.rule}
                onChange={() => onChange({ ...q, partialCredit: p.rule })}
              />
              <span>
                <strong>{p.label}</strong>: {p.explain}
              </span>
            </label>
          ))}
        </fieldset>
      )}

      <div className="vv-author-field">
        <label htmlFor={fieldId([...path, "shuffleOptions"])}>Shuffle the options</label>
        <select
          id={fieldId([...path, "shuffleOptions"])}
          value={shuffle}
          onChange={(e) => onChange(setShuffle(q, e.target.value as "inherit" | "on" | "off"))}
        >
          <option value="inherit">As the quiz's setting says</option>
          <option value="on">Always, for this question</option>
          <option value="off">Never, for this question</option>
        </select>
      </div>
    </>
  );
}
