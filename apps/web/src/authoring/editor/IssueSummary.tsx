// Every issue of the draft in one list, each a button that opens its question and focuses the field it concerns
// (issues.ts focusTarget). Empty when the draft would publish as it is.
import type { DraftIssue, QuestionInput } from "@volumevisual/quiz-schema";
import { describePath, focusTarget, questionIndexOf } from "../draft/issues.ts";

export function IssueSummary(props: {
  issues: readonly DraftIssue[];
  questions: readonly QuestionInput[];
  onOpenQuestion: (index: number) => void;
}) {
  const { issues, questions, onOpenQuestion } = props;
  if (issues.length === 0)
    return (
      <p className="vv-author-summary vv-author-summary--ok" role="status">
        No issues: the draft can be published.
      </p>
    );
  const go = (issue: DraftIssue) => {
    const q = questionIndexOf(issue.path);
    if (q !== null) onOpenQuestion(q);
    // The question's fields are on the page after the next render.
    requestAnimationFrame(() => {
      const id = focusTarget(issue.path, (id) => document.getElementById(id) !== null);
      const el = id ? document.getElementById(id) : null;
      el?.scrollIntoView({ block: "center" });
      el?.focus();
    });
  };
  return (
    <section className="vv-author-summary" aria-labelledby="issues-heading">
      <h2 id="issues-heading">
        {issues.length} {issues.length === 1 ? "issue keeps" : "issues keep"} the draft from being published
      </h2>
      <ul>
        {issues.map((issue, n) => {
          const q = questionIndexOf(issue.path);
          const where =
            q === null
              ? describePath(issue.path) || "the quiz"
              : `${questions[q]?.title || questions[q]?.id || `Question ${q + 1}`}${
                  issue.path.length > 2 ? `, ${describePath(issue.path.slice(2))}` : ""
                }`;
          return (
            <li key={n}>
              <button type="button" className="vv-author-summary__link" onClick={() => go(issue)}>
                <span className="vv-author-summary__where">{where}</span>: {issue.message}
              </button>
            </li>
          );
        })}
      </ul>
    </section>
  );
}
