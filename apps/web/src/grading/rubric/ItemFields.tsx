// The fields of a rubric item, for a new one and an edit: points (negative for a deduction), the description the
// student reads after release, and the note only graders read. Each field says what is wrong with it.
import { useId } from "react";
import { parsePoints } from "./rubric-selection.ts";

export interface ItemFieldValues {
  points: string;
  description: string;
  graderNote: string;
}

export function itemFieldsProblem(v: ItemFieldValues): string | null {
  if (parsePoints(v.points) === null) return "Give the points as a number between -1000 and 1000 (e.g. 3 or -2).";
  if (v.description.trim() === "") return "Describe the item: the student reads this description.";
  return null;
}

export function ItemFields(props: { values: ItemFieldValues; onChange: (v: ItemFieldValues) => void }) {
  const id = useId();
  const { values, onChange } = props;
  const badPoints = values.points.trim() !== "" && parsePoints(values.points) === null;
  return (
    <div className="vv-rubric__fields">
      <label htmlFor={`${id}-points`}>Points</label>
      <input
        id={`${id}-points`}
        type="text"
        inputMode="decimal"
        value={values.points}
        aria-invalid={badPoints}
        aria-describedby={`${id}-points-hint`}
        onChange={(e) => onChange({ ...values, points: e.target.value })}
      />
      <span id={`${id}-points-hint`} className="vv-muted">
        {badPoints ? "Not a number." : "Negative for a deduction."}
      </span>
      <label htmlFor={`${id}-description`}>Description (the student sees it)</label>
      <input
        id={`${id}-description`}
        type="text"
        maxLength={500}
        value={values.description}
        onChange={(e) => onChange({ ...values, description: e.target.value })}
      />
      <label htmlFor={`${id}-note`}>Note for graders (never shown to students)</label>
      <textarea
        id={`${id}-note`}
        rows={2}
        maxLength={2000}
        value={values.graderNote}
        onChange={(e) => onChange({ ...values, graderNote: e.target.value })}
      />
    </div>
  );
}
