// An instructor's edit of a rubric item: the new points, description or note and why, then a preview of every
// answer that has the item (old → new points, and whether its student has seen it), then Apply, which names the
// previewed version so that an item changed in between is refused (409) and previewed again.
import type { RescorePreview, RubricItem, RubricItemEditResult } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { HttpError } from "../../lib/http/http-error.ts";
import { ItemFields, itemFieldsProblem, type ItemFieldValues } from "./ItemFields.tsx";
import { applyRubricEdit, previewRubricEdit } from "./rubric-api.ts";
import { parsePoints } from "./rubric-selection.ts";

const why = (err: unknown) => (err instanceof Error ? err.message : String(err));

function PreviewTable({ preview, noteOnly }: { preview: RescorePreview; noteOnly: boolean }) {
  if (noteOnly) return <p>Only the note for graders changes: no score changes.</p>;
  if (preview.answers.length === 0) return <p>No answer has this item: no score changes.</p>;
  return (
    <>
      <p>
        {preview.answers.length} answer(s) have this item; {preview.changes} change points.
      </p>
      <div className="vv-admin__scroll">
        <table className="vv-admin__table">
          <caption className="vv-visually-hidden">Answers the edit re-scores</caption>
          <thead>
            <tr>
              <th scope="col">Student</th>
              <th scope="col">Attempt</th>
              <th scope="col">Old → new</th>
              <th scope="col">Released</th>
            </tr>
          </thead>
          <tbody>
            {preview.answers.map((a) => (
              <tr key={a.attemptId} data-attempt={a.attemptId}>
                <th scope="row">{a.student.displayName}</th>
                <td>{a.attemptNumber}</td>
                <td>
                  {a.oldPoints === null ? "—" : formatPoints(a.oldPoints)} → {formatPoints(a.newPoints)}
                </td>
                <td>{a.released ? "yes: the history keeps what the student saw" : "no"}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </>
  );
}

export function ItemEditor(props: {
  placementId: string;
  item: RubricItem;
  onApplied: (result: RubricItemEditResult) => void;
  onClose: () => void;
}) {
  const { item } = props;
  const [values, setValues] = useState<ItemFieldValues>({
    points: String(item.points),
    description: item.description,
    graderNote: item.graderNote,
  });
  const [reason, setReason] = useState("");
  const [preview, setPreview] = useState<RescorePreview | null>(null);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);

  const noteOnly = (() => {
    const points = parsePoints(values.points);
    return points === item.points && values.description.trim() === item.description;
  })();
  const change = () => ({
    points: parsePoints(values.points)!,
    description: values.description.trim(),
    graderNote: values.graderNote,
  });

  async function showPreview() {
    const problem = itemFieldsProblem(values);
    if (problem) return setError(problem);
    setBusy(true);
    setError(null);
    try {
      const c = change();
      setPreview(await previewRubricEdit(props.placementId, item.id, { points: c.points, description: c.description }));
    } catch (err) {
      setError(`The preview could not be made: ${why(err)}`);
    } finally {
      setBusy(false);
    }
  }

  async function apply() {
    if (!preview) return;
    setBusy(true);
    setError(null);
    try {
      const result = await applyRubricEdit(props.placementId, item.id, {
        ...change(),
        expectedVersion: preview.expectedVersion,
        reason: reason.trim(),
      });
      props.onApplied(result);
    } catch (err) {
      if (err instanceof HttpError && err.status === 409) setPreview(null);
      setError(
        err instanceof HttpError && err.status === 409
          ? `${err.message} Nothing was changed.`
          : `The edit was not applied: ${why(err)} Nothing was changed; try again.`,
      );
    } finally {
      setBusy(false);
    }
  }

  return (
    <form
      className="vv-rubric__editor"
      aria-label={`Edit rubric item: ${item.description}`}
      onSubmit={(e) => {
        e.preventDefault();
        void (preview ? apply() : showPreview());
      }}
    >
      <ItemFields
        values={values}
        onChange={(v) => {
          setValues(v);
          setPreview(null);
        }}
      />
      <label className="vv-rubric__reason">
        Why (kept in the item&apos;s history)
        <input type="text" maxLength={500} value={reason} onChange={(e) => setReason(e.target.value)} />
      </label>
      {preview && <PreviewTable preview={preview} noteOnly={noteOnly} />}
      {error && (
        <p role="alert" className="vv-admin__error">
          {error}
        </p>
      )}
      <div className="vv-admin__actions">
        {preview ? (
          <button type="submit" className="vv-button vv-button--primary vv-button--small" disabled={busy}>
            {busy ? "Applying…" : noteOnly ? "Save the note" : `Apply to ${preview.answers.length} answer(s)`}
          </button>
        ) : (
          <button type="submit" className="vv-button vv-button--small" disabled={busy}>
            {busy ? "Making the preview…" : "Preview who changes"}
          </button>
        )}
        <button type="button" className="vv-button vv-button--small" onClick={props.onClose} disabled={busy}>
          Cancel
        </button>
      </div>
    </form>
  );
}
