// The editor's form fields: each one labelled, with its draft path as its id (issues.ts fieldId, so the issue
// list can focus it) and its issues under it. Numbers keep what is typed while it is not a number yet (an empty
// box stores null, which the draft's issues then name), so nothing typed is thrown away.
import type { DraftIssue } from "@volumevisual/quiz-schema";
import { useRef, useState, type ReactNode } from "react";
import { ImageInsertButton } from "./../images/ImageInsertButton.tsx";
import { fieldId, issuesAt, type Path } from "../draft/issues.ts";
import { FieldIssues, invalidProps } from "./FieldIssues.tsx";

interface Common {
  label: ReactNode;
  path: Path;
  issues: readonly DraftIssue[];
  hint?: ReactNode;
  className?: string;
}

function Field({ label, path, issues, hint, className, children }: Common & { children: ReactNode }) {
  const own = issuesAt(issues, path, true);
  return (
    <div className={`vv-author-field ${className ?? ""}`} data-invalid={own.length > 0 || undefined}>
      <label htmlFor={fieldId(path)}>{label}</label>
      {children}
      {hint && <p className="vv-author-field__hint">{hint}</p>}
      <FieldIssues issues={own} path={path} />
    </div>
  );
}

export function TextField(
  props: Common & { value: string | undefined; onChange: (v: string) => void; maxLength?: number },
) {
  const own = issuesAt(props.issues, props.path, true);
  return (
    <Field {...props}>
      <input
        id={fieldId(props.path)}
        type="text"
        value={props.value ?? ""}
        maxLength={props.maxLength}
        onChange={(e) => props.onChange(e.target.value)}
        {...invalidProps(own, props.path)}
      />
    </Field>
  );
}

export function NumberField(
  props: Common & {
    value: number | null | undefined;
    onChange: (v: number | null) => void;
    min?: number;
    max?: number;
    step?: number | "any";
  },
) {
  const own = issuesAt(props.issues, props.path, true);
  const shown = (v: number | null | undefined) => (v === null || v === undefined ? "" : String(v));
  const [text, setText] = useState(shown(props.value));
  const [seen, setSeen] = useState(props.value);
  // Another change of the value (undo, a reload) shows; the author's own typing ("1." for 1) is kept as typed.
  if (props.value !== seen) {
    setSeen(props.value);
    if (!(text !== "" && Number(text) === props.value)) setText(shown(props.value));
  }
  return (
    <Field {...props}>
      <input
        id={fieldId(props.path)}
        type="number"
        inputMode="decimal"
        value={text}
        min={props.min}
        max={props.max}
        step={props.step ?? "any"}
        onChange={(e) => {
          setText(e.target.value);
          const n = e.target.value.trim() === "" ? null : Number(e.target.value);
          props.onChange(n === null || Number.isFinite(n) ? n : null);
        }}
        {...invalidProps(own, props.path)}
      />
    </Field>
  );
}

/** A Markdown field: a textarea, with a button that inserts an uploaded image of the course at the cursor. */
export function MarkdownField(
  props: Common & { value: string | undefined; onChange: (v: string) => void; rows?: number; maxLength?: number },
) {
  const own = issuesAt(props.issues, props.path, true);
  const area = useRef<HTMLTextAreaElement>(null);
  const insert = (markdown: string) => {
    const el = area.current;
    const value = props.value ?? "";
    const start = el?.selectionStart ?? value.length;
    const end = el?.selectionEnd ?? value.length;
    const next = value.slice(0, start) + markdown + value.slice(end);
    props.onChange(next);
    requestAnimationFrame(() => {
      if (!el) return;
      el.focus();
      el.setSelectionRange(start + markdown.length, start + markdown.length);
    });
  };
  return (
    <Field {...props} className={`vv-author-field--markdown ${props.className ?? ""}`}>
      <textarea
        ref={area}
        id={fieldId(props.path)}
        value={props.value ?? ""}
        rows={props.rows ?? 4}
        maxLength={props.maxLength}
        onChange={(e) => props.onChange(e.target.value)}
        {...invalidProps(own, props.path)}
      />
      <div className="vv-author-field__tools">
        <span className="vv-author-field__hint">Markdown; math as $…$ or $$…$$.</span>
        <ImageInsertButton onInsert={insert} />
      </div>
    </Field>
  );
}

export function CheckField(props: { label: ReactNode; checked: boolean; onChange: (v: boolean) => void; id: string }) {
  return (
    <label className="vv-author-check" htmlFor={props.id}>
      <input id={props.id} type="checkbox" checked={props.checked} onChange={(e) => props.onChange(e.target.checked)} />
      <span>{props.label}</span>
    </label>
  );
}
