// A placement setting with a few named choices, as radio buttons in a fieldset (the settings form's release and
// reveal policies). A note, when given, explains why the whole field is disabled and is read with it.
import { type ReactNode, useId } from "react";

export function ChoiceField<T extends string>(props: {
  legend: string;
  choices: readonly (readonly [T, string])[];
  value: T;
  onChange: (v: T) => void;
  disabled: boolean;
  note?: ReactNode;
}) {
  const name = useId();
  const noteId = useId();
  return (
    <fieldset className="vv-admin__field" disabled={props.disabled} aria-describedby={props.note ? noteId : undefined}>
      <legend>{props.legend}</legend>
      {props.choices.map(([value, label]) => (
        <label key={value} className="vv-admin__choice">
          <input
            type="radio"
            name={name}
            value={value}
            checked={props.value === value}
            onChange={() => props.onChange(value)}
          />
          {label}
        </label>
      ))}
      {props.note && (
        <p id={noteId} className="vv-muted">
          {props.note}
        </p>
      )}
    </fieldset>
  );
}
