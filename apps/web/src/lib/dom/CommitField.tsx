// A labelled text entry that commits on Enter or on leaving the field and reverts on Escape, so what is typed on the
// way ("12" on the way to "120") is never applied. `parse` says what it accepts; a refused entry shows its message,
// announced, and keeps the last good value. Mount it with a key that changes with `value`, so an outside change
// replaces what is shown. The color picker's hex entry and the transfer function editor's numbers are two of these.
import { type HTMLAttributes, useId, useState } from "react";
import { commitEntry, type EntryParse } from "./commit-entry.ts";

export interface CommitFieldProps<T> {
  label: string;
  /** What the field shows: the current value, formatted. */
  value: string;
  parse: (text: string) => EntryParse<T>;
  onCommit: (value: T) => void;
  disabled?: boolean;
  inputMode?: HTMLAttributes<HTMLInputElement>["inputMode"];
  maxLength?: number;
  /** Class names of the label, its text, the input and the error message. */
  classes: { field: string; label?: string; input: string; error: string };
}

export function CommitField<T>(props: CommitFieldProps<T>) {
  const { value, classes } = props;
  const [draft, setDraft] = useState(value);
  const [error, setError] = useState<string | null>(null);
  const errorId = useId();
  const commit = () => {
    const outcome = commitEntry(draft, value, props.parse);
    if ("error" in outcome) {
      setError(outcome.error);
      return;
    }
    setError(null);
    setDraft(value);
    if ("commit" in outcome) props.onCommit(outcome.commit);
  };
  return (
    <label className={classes.field}>
      <span className={classes.label}>{props.label}</span>
      <input
        className={classes.input}
        type="text"
        inputMode={props.inputMode}
        autoComplete="off"
        spellCheck={false}
        maxLength={props.maxLength}
        value={draft}
        disabled={props.disabled ?? false}
        aria-invalid={error ? true : undefined}
        aria-describedby={error ? errorId : undefined}
        onChange={(e) => setDraft(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key === "Enter") commit();
          if (e.key === "Escape") {
            setDraft(value);
            setError(null);
          }
        }}
      />
      {error && (
        <span id={errorId} className={classes.error} role="alert">
          {error}
        </span>
      )}
    </label>
  );
}
