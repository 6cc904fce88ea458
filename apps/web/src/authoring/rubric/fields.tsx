// The rubric editor's entries: numbers and text that commit on Enter or on leaving the field (lib/dom/CommitField.tsx,
// so "0." on the way to "0.5" is never applied and a refused entry keeps the last good value with a message), and
// the draft's issues shown beside the field they concern.
import type { DraftIssue } from "@volumevisual/quiz-schema";
import type { ReactNode } from "react";
import { CommitField } from "../../lib/dom/CommitField.tsx";
import type { EntryParse } from "../../lib/dom/commit-entry.ts";

const classes = {
  field: "vv-rubric-editor__field",
  label: "vv-rubric-editor__field-label",
  input: "vv-rubric-editor__input",
  error: "vv-rubric-editor__field-error",
};

const show = (n: number | undefined) => (n === undefined ? "" : String(n));

/** Parses a typed number within [min, max] (exclusive of min with `aboveMin`); blank means "none" when optional. */
export function parseNumber(
  text: string,
  o: { min?: number; max?: number; aboveMin?: boolean; optional?: boolean },
): EntryParse<number | undefined> {
  const t = text.trim();
  if (t === "") return o.optional ? { value: undefined, text: "" } : { error: "Enter a number." };
  const n = Number(t.replace(",", "."));
  if (!Number.isFinite(n)) return { error: `"${t}" is not a number; enter one like 0.5.` };
  if (o.min !== undefined && (o.aboveMin ? n <= o.min : n < o.min))
    return { error: `Enter a number ${o.aboveMin ? "above" : "of at least"} ${o.min}.` };
  if (o.max !== undefined && n > o.max) return { error: `Enter a number of at most ${o.max}.` };
  return { value: n, text: String(n) };
}

export interface NumberEntryProps {
  label: string;
  value: number | undefined;
  min?: number;
  max?: number;
  aboveMin?: boolean;
  /** Blank is allowed and means "no bound". */
  optional?: boolean;
  onChange: (value: number | undefined) => void;
}

export function NumberEntry({ label, value, onChange, ...bounds }: NumberEntryProps) {
  const shown = show(value);
  return (
    <CommitField<number | undefined>
      key={shown}
      label={bounds.optional ? `${label} (blank: none)` : label}
      value={shown}
      parse={(text) => parseNumber(text, bounds)}
      onCommit={onChange}
      inputMode="decimal"
      classes={classes}
    />
  );
}

export function TextEntry(props: {
  label: string;
  value: string;
  maxLength: number;
  parse?: (text: string) => EntryParse<string>;
  onChange: (value: string) => void;
}) {
  const parse =
    props.parse ??
    ((text: string): EntryParse<string> =>
      text.trim() === "" ? { error: `${props.label} must not be empty.` } : { value: text.trim(), text: text.trim() });
  return (
    <CommitField<string>
      key={props.value}
      label={props.label}
      value={props.value}
      parse={parse}
      onCommit={props.onChange}
      maxLength={props.maxLength}
      classes={classes}
    />
  );
}

export function SelectEntry<T extends string>(props: {
  label: string;
  value: T;
  options: readonly { value: T; label: string }[];
  onChange: (value: T) => void;
}) {
  return (
    <label className={classes.field}>
      <span className={classes.label}>{props.label}</span>
      <select className={classes.input} value={props.value} onChange={(e) => props.onChange(e.target.value as T)}>
        {props.options.map((o) => (
          <option key={o.value} value={o.value}>
            {o.label}
          </option>
        ))}
      </select>
    </label>
  );
}

/** The draft's issues of one place, said in words, each marked so it does not rely on color. */
export function Issues({ issues }: { issues: readonly DraftIssue[] }) {
  if (issues.length === 0) return null;
  return (
    <ul className="vv-rubric-editor__issues">
      {issues.map((i, n) => (
        <li key={n} className="vv-rubric-editor__issue">
          <span aria-hidden="true">⚠ </span>
          {i.message}
        </li>
      ))}
    </ul>
  );
}

/** A row of "take from ..." buttons with what they would take, under a form. */
export function Pickers({ children }: { children: ReactNode }) {
  return <div className="vv-rubric-editor__pickers">{children}</div>;
}
