// The score of the answer on screen: for a parameter task each criterion with the grader's points and reason, the
// submitted values it checked (dashboard/answer-view.ts) and a field to override its points with a comment; for
// other questions a total. Then a free adjustment (positive or negative; the total is clamped to 0..max and shown
// so) with feedback, and the two ways out: save a person's score, or accept the grader's.
import type { GradingAnswer } from "@volumevisual/quiz-schema";
import { useId } from "react";
import { NumberField } from "./NumberField.tsx";
import { draftTotal, setCriterion, type ScoreDraft } from "./score-draft.ts";

const KEY_OF = (i: number) => (i < 9 ? String(i + 1) : i === 9 ? "0" : null);

function CriteriaRows(props: {
  answer: GradingAnswer;
  draft: ScoreDraft;
  disabled: boolean;
  onChange: (d: ScoreDraft) => void;
}) {
  const { answer, draft } = props;
  const saved = new Map(answer.score?.criteria.map((c) => [c.id, c]) ?? []);
  const checks = new Map(answer.checks.map((c) => [c.id, c.values]));
  return (
    <table className="vv-criteria vv-grade-criteria">
      <caption className="vv-visually-hidden">Criteria of {answer.question.title ?? answer.question.id}</caption>
      <thead>
        <tr>
          <th scope="col">Key</th>
          <th scope="col">Criterion, the grader&apos;s reason and the submitted values</th>
          <th scope="col">Points</th>
          <th scope="col">Comment</th>
        </tr>
      </thead>
      <tbody>
        {draft.criteria.map((c, i) => {
          const s = saved.get(c.id);
          const values = checks.get(c.id) ?? [];
          const key = KEY_OF(i);
          return (
            <tr key={c.id} data-criterion={c.id} data-points={c.points} data-changed={c.changed || undefined}>
              <td>{key && <kbd>{key}</kbd>}</td>
              <th scope="row">
                {c.label}{" "}
                <span className="vv-muted">
                  (grader: {s?.pending ? "left for a person" : `${s?.points ?? "–"} of ${c.maxPoints}`})
                </span>
                {s?.comment && <p className="vv-criteria__comment">{s.comment}</p>}
                {values.length > 0 && (
                  <ul className="vv-grade-values" aria-label={`${c.label}: submitted values`}>
                    {values.map((v) => (
                      <li key={v.name}>
                        {v.name} {v.expected}: submitted <strong>{v.submitted}</strong>
                      </li>
                    ))}
                  </ul>
                )}
              </th>
              <td>
                <NumberField
                  min={0}
                  max={c.maxPoints}
                  aria-label={`${c.label}: points of ${c.maxPoints}`}
                  value={c.points}
                  disabled={props.disabled}
                  onValue={(n) => props.onChange(setCriterion(draft, i, { points: n }))}
                />{" "}
                / {c.maxPoints}
              </td>
              <td>
                <input
                  type="text"
                  aria-label={`${c.label}: comment`}
                  value={c.comment}
                  disabled={props.disabled}
                  onChange={(e) => props.onChange(setCriterion(draft, i, { comment: e.target.value }))}
                />
              </td>
            </tr>
          );
        })}
      </tbody>
    </table>
  );
}

export function ScorePanel(props: {
  answer: GradingAnswer;
  draft: ScoreDraft;
  busy: boolean;
  /** Text questions: the rubric items panel scores them, so this panel only offers to accept. */
  criteriaByRubricPanel: boolean;
  onChange: (d: ScoreDraft) => void;
  onSave: () => void;
  onAccept: () => void;
}) {
  const { answer, draft } = props;
  const max = answer.question.points;
  const total = draftTotal(draft, max);
  const adjustmentId = useId();
  const feedbackId = useId();
  const canAccept = answer.score?.status === "graded" && !answer.reviewed;
  const disabled = props.busy;
  const acceptButton = (
    <button
      type="button"
      className="vv-button"
      disabled={disabled || !canAccept}
      onClick={props.onAccept}
      aria-keyshortcuts="a"
    >
      Accept the grader&apos;s score and go on (a)
    </button>
  );
  // Text questions: the rubric items panel has the points, the adjustment and the feedback.
  if (props.criteriaByRubricPanel) return <p className="vv-grade-score__actions">{acceptButton}</p>;
  return (
    <form
      className="vv-grade-score"
      aria-label="Score"
      noValidate
      onSubmit={(e) => {
        e.preventDefault();
        props.onSave();
      }}
    >
      {draft.criteria.length > 0 ? (
        <CriteriaRows answer={answer} draft={draft} disabled={disabled} onChange={props.onChange} />
      ) : (
        <label className="vv-grade-score__row">
          Points{" "}
          <NumberField
            min={0}
            max={max}
            aria-label={`Points of ${max}`}
            value={draft.total}
            disabled={disabled}
            onValue={(n) => props.onChange({ ...draft, total: n })}
          />{" "}
          / {max}
        </label>
      )}
      <div className="vv-grade-score__row">
        <label htmlFor={adjustmentId}>Adjustment (points added, or taken with a minus)</label>{" "}
        <NumberField
          id={adjustmentId}
          min={-max}
          max={max}
          value={draft.adjustment}
          disabled={disabled}
          onValue={(n) => props.onChange({ ...draft, adjustment: n })}
        />
      </div>
      <p className="vv-grade-score__total" data-total={total.clamped}>
        Total: <strong>{total.clamped}</strong> of {max}
        {total.raw !== total.clamped && (
          <span className="vv-muted">
            {" "}
            ({total.raw} before clamping: a score stays between 0 and {max})
          </span>
        )}
      </p>
      <label htmlFor={feedbackId} className="vv-admin__feedback">
        Feedback for the student
      </label>
      <textarea
        id={feedbackId}
        rows={2}
        value={draft.feedback}
        disabled={disabled}
        onChange={(e) => props.onChange({ ...draft, feedback: e.target.value })}
      />
      <p className="vv-grade-score__actions">
        <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
          Save score
        </button>{" "}
        {acceptButton}
      </p>
    </form>
  );
}
