// The draft's issues (paths relative to the question) beside the field they concern.
import type { DraftIssue } from "@volumevisual/quiz-schema";

/** The issues whose path starts with `prefix`. */
export function issuesUnder(issues: readonly DraftIssue[], ...prefix: (string | number)[]): DraftIssue[] {
  return issues.filter((i) => prefix.every((p, k) => i.path[k] === p));
}

export function FieldIssues({ id, issues }: { id?: string; issues: readonly DraftIssue[] }) {
  if (issues.length === 0) return null;
  return (
    <ul id={id} className="vv-pt-issues" role="list">
      {issues.map((i) => (
        <li key={`${i.path.join(".")}:${i.message}`} className="vv-pt-issue">
          {i.path.length > 1 && <code>{i.path.slice(1).join(".")}</code>} {i.message}
        </li>
      ))}
    </ul>
  );
}
