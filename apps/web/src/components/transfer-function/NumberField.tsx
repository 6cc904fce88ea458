// The editor's number entry (lib/dom/CommitField.tsx): it commits on Enter or on leaving the field, so typing "12"
// on the way to "120" never moves a point to 12. Mount it with a key that changes with `value`.
import { CommitField } from "../../lib/dom/CommitField.tsx";
import { parseNumberEntry } from "./model/format.ts";

export interface NumberFieldProps {
  label: string;
  /** The current value, formatted for display. */
  value: string;
  disabled?: boolean;
  onCommit: (value: number) => void;
}

const classes = {
  field: "vv-tf__field",
  label: "vv-tf__field-label",
  input: "vv-tf__input",
  error: "vv-tf__field-error",
};

export function NumberField({ label, value, disabled = false, onCommit }: NumberFieldProps) {
  return (
    <CommitField
      label={label}
      value={value}
      parse={(text) => parseNumberEntry(label, text)}
      onCommit={onCommit}
      disabled={disabled}
      inputMode="decimal"
      classes={classes}
    />
  );
}
