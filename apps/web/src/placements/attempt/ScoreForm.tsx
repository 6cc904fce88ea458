// A person's score for one question (PUT /api/attempts/:id/scores/:questionId): a total and feedback for text and
// choice questions, points and a comment per rubric criterion for parameter tasks. The form shows the current
// score, the grader's points and sentences included, until someone edits it; a criterion the grader left for a
// person is marked and starts empty. A saved score is a person's, and stands over the grader's.
import type { ParameterTask, Question, QuestionScore } from "@volumevisual/quiz-schema";
import { type FormEvent, useState } from "react";
import { putScore } from "../../quiz/api/quiz-api.ts";
import { draftOf, inputOf, type CriterionDraft, type ScoreDraft } from "./score-draft.ts";
import { QuizText } from "../../quiz/text/QuizText.tsx";

function CriteriaTable(props: {
  label: string;
  rubric: ParameterTask["rubric"]["criteria"];
  score: QuestionScore | undefined;
  draft: ScoreDraft;
  disabled: boolean;
  onChange: (id: string, next: CriterionDraft) => void;
}) {
  const saved = new Map(props.score?.criteria.map((c) => [c.id, c]) ?? []);
  return (
    <table className="vv-criteria">
      <caption className="vv-visually-hidden">Rubric of {props.label}</caption>
      <thead>
        <tr>
          <th scope="col">Criterion</th>
          <th scope="col">Points</th>
          <th scope="col">Comment</th>
        </tr>
      </thead>
      <tbody>
        {props.rubric.map((c) => {
          const d = props.draft.criteria[c.id] ?? { points: "", comment: "" };
          const s = saved.get(c.id);
          return (
            <tr key={c.id} data-criterion={c.id} data-pending={s?.pending ?? undefined}>
              <th scope="row">
                {c.label} <span className="vv-muted">({c.kind})</span>
                {s?.pending && (
                  <>
                    {" "}
                    <span className="vv-criteria__pending">judged by a person: waiting for a score</span>
                  </>
                )}
                {c.kind === "manual" && (
                  <div className="vv-criteria__comment">
                    Guidance: <QuizText source={c.guidance} inline />
                  </div>
                )}
                {s?.comment && !s.pending && (
                  <p className="vv-criteria__comment">
                    {props.score?.source === "grader" ? "The grader found: " : "Comment: "}
                    {s.comment}
                  </p>
                )}
              </th>
              <td>
                <input
                  type="number"
                  min={0}
                  max={c.points}
                  step="any"
                  aria-label={`${props.label}, ${c.label}: points of ${c.points}`}
                  value={d.points}
                  disabled={props.disabled}
                  onChange={(e) => props.onChange(c.id, { ...d, points: e.target.value })}
                />{" "}
                / {c.points}
              </td>
              <td>
                <input
                  type="text"
                  aria-label={`${props.label}, ${c.label}: comment`}
                  value={d.comment}
                  disabled={props.disabled}
                  onChange={(e) => props.onChange(c.id, { ...d, comment: e.target.value })}
                />
              </td>
            </tr>
          );
        })}
      </tbody>
    </table>
  );
}

export function ScoreForm(props: {
  attemptId: string;
  question: Question;
  score: QuestionScore | undefined;
  submitted: boolean;
  onSaved: (score: QuestionScore) => void;
}) {
  const q = props.question;
  const [edited, setEdited] = useState<ScoreDraft | null>(null);
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);
  const draft = edited ?? draftOf(q, props.score);
  const label = q.title ?? q.id;

  async function save(e: FormEvent) {
    e.preventDefault();
    setResult(null);
    const checked = inputOf(q, draft);
    if ("error" in checked) return setResult({ ok: false, text: checked.error });
    setBusy(true);
    try {
      const saved = await putScore(props.attemptId, q.id, checked.input);
      setEdited(null);
      props.onSaved(saved);
      setResult({ ok: true, text: `Saved: ${saved.points} of ${saved.maxPoints} points.` });
    } catch (err) {
      setResult({ ok: false, text: `Not saved: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setBusy(false);
    }
  }

  const disabled = busy || !props.submitted;
  return (
    <form className="vv-admin__score" onSubmit={(e) => void save(e)} noValidate aria-label={`Score for ${label}`}>
      {q.kind === "parameter-task" ? (
        <CriteriaTable
          label={label}
          rubric={q.rubric.criteria}
          score={props.score}
          draft={draft}
          disabled={disabled}
          onChange={(id, next) => setEdited({ ...draft, criteria: { ...draft.criteria, [id]: next } })}
        />
      ) : (
        <label>
          Points{" "}
          <input
            type="number"
            min={0}
            max={q.points}
            step="any"
            aria-label={`${label}: points of ${q.points}`}
            value={draft.total}
            disabled={disabled}
            onChange={(e) => setEdited({ ...draft, total: e.target.value })}
          />{" "}
          / {q.points}
        </label>
      )}
      <label className="vv-admin__feedback">
        Feedback for the student
        <textarea
          rows={3}
          value={draft.feedback}
          disabled={disabled}
          aria-label={`${label}: feedback for the student`}
          onChange={(e) => setEdited({ ...draft, feedback: e.target.value })}
        />
      </label>
      <button type="submit" className="vv-button vv-button--primary" disabled={disabled}>
        Save score
      </button>{" "}
      {edited && !busy && (
        <>
          <button type="button" className="vv-button vv-button--small" onClick={() => setEdited(null)}>
            Discard changes
          </button>{" "}
        </>
      )}
      <span role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
        {result?.text}
      </span>
    </form>
  );
}
