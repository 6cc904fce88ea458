// Adding a rubric item while grading (TAs and instructors): it comes last, and is applied at once to the answers
// shown unless the grader unticks that.
import type { RubricItem } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { ItemFields, itemFieldsProblem, type ItemFieldValues } from "./ItemFields.tsx";
import { createRubricItem } from "./rubric-api.ts";
import { parsePoints } from "./rubric-selection.ts";

const EMPTY: ItemFieldValues = { points: "", description: "", graderNote: "" };

export function NewItemForm(props: {
  placementId: string;
  questionId: string;
  answers: number;
  onCreated: (item: RubricItem, apply: boolean) => void;
}) {
  const [open, setOpen] = useState(false);
  const [values, setValues] = useState(EMPTY);
  const [apply, setApply] = useState(true);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);

  if (!open)
    return (
      <button type="button" className="vv-button vv-button--small" onClick={() => setOpen(true)}>
        Add a rubric item
      </button>
    );

  async function create() {
    const problem = itemFieldsProblem(values);
    if (problem) return setError(problem);
    setBusy(true);
    setError(null);
    try {
      const item = await createRubricItem(props.placementId, props.questionId, {
        points: parsePoints(values.points)!,
        description: values.description.trim(),
        graderNote: values.graderNote,
      });
      setValues(EMPTY);
      setOpen(false);
      props.onCreated(item, apply);
    } catch (err) {
      setError(`The item was not added: ${err instanceof Error ? err.message : String(err)} Try again.`);
    } finally {
      setBusy(false);
    }
  }

  return (
    <form
      className="vv-rubric__new"
      aria-label="New rubric item"
      onSubmit={(e) => {
        e.preventDefault();
        void create();
      }}
    >
      <ItemFields values={values} onChange={setValues} />
      <label className="vv-admin__choice">
        <input type="checkbox" checked={apply} onChange={(e) => setApply(e.target.checked)} />
        Apply it to {props.answers === 1 ? "this answer" : `these ${props.answers} answers`}
      </label>
      {error && (
        <p role="alert" className="vv-admin__error">
          {error}
        </p>
      )}
      <div className="vv-admin__actions">
        <button type="submit" className="vv-button vv-button--primary vv-button--small" disabled={busy}>
          {busy ? "Adding…" : "Add item"}
        </button>
        <button type="button" className="vv-button vv-button--small" onClick={() => setOpen(false)} disabled={busy}>
          Cancel
        </button>
      </div>
    </form>
  );
}
