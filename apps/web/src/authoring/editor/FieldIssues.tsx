// The issues of one field, under it, tied to it for screen readers (aria-describedby the field's issuesId).
import type { DraftIssue } from "@volumevisual/quiz-schema";
import { fieldId, type Path } from "../draft/issues.ts";

export const issuesId = (path: Path) => `${fieldId(path)}-issues`;

export function FieldIssues({ issues, path }: { issues: readonly DraftIssue[]; path: Path }) {
  if (issues.length === 0) return null;
  return (
    <ul id={issuesId(path)} className="vv-author-issues">
      {issues.map((i, n) => (
        <li key={n}>{i.message}</li>
      ))}
    </ul>
  );
}

/** Props for a field with issues: invalid, and described by its issue list. */
export const invalidProps = (issues: readonly DraftIssue[], path: Path) =>
  issues.length > 0 ? { "aria-invalid": true as const, "aria-describedby": issuesId(path) } : {};
