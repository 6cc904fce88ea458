// The quiz's questions in order, the open one marked: open, move (buttons, or Alt+Arrow keys on a question),
// duplicate and remove (with an undo), add one of each kind, or copy some from the question bank
// (bank/CopyQuestionsDialog.tsx). Moving keeps the focus on the moved question, so the keys can move it again.
import type { DraftIssue } from "@volumevisual/quiz-schema";
import { useRef, useState, type KeyboardEvent } from "react";
import { CopyQuestionsDialog } from "../bank/CopyQuestionsDialog.tsx";
import { issuesUnder } from "../draft/issues.ts";
import { kindLabel, QUESTION_KINDS } from "../draft/starters.ts";
import { useDraft } from "./draft-context.tsx";

export function QuestionList({ quizId, issues }: { quizId: string; issues: readonly DraftIssue[] }) {
  const questions = useDraft((s) => s.draft.questions);
  const selected = useDraft((s) => s.selected);
  const removed = useDraft((s) => s.removed);
  const { select, moveQuestion, duplicateQuestion, removeQuestion, undoRemove, addQuestion, adopt, flush } = useDraft(
    (s) => s,
  );
  const [copying, setCopying] = useState(false);
  const items = useRef<(HTMLButtonElement | null)[]>([]);

  const move = (from: number, to: number) => {
    if (to < 0 || to >= questions.length) return;
    moveQuestion(from, to);
    // The moved question's button is at its new place after the next render.
    requestAnimationFrame(() => items.current[to]?.focus());
  };
  const onKey = (e: KeyboardEvent, i: number) => {
    if (!e.altKey) return;
    if (e.key === "ArrowUp") {
      e.preventDefault();
      move(i, i - 1);
    } else if (e.key === "ArrowDown") {
      e.preventDefault();
      move(i, i + 1);
    }
  };

  return (
    <nav className="vv-author-list" aria-labelledby="questions-heading">
      <h2 id="questions-heading">Questions</h2>
      <p className="vv-author-field__hint" id="reorder-hint">
        Alt + ↑ / ↓ on a question moves it.
      </p>
      <ol>
        {questions.map((q, i) => {
          const count = issuesUnder(issues, ["questions", i]).length;
          const label = q.title || q.id || `Question ${i + 1}`;
          return (
            <li key={i} className="vv-author-list__item" aria-current={i === selected ? "true" : undefined}>
              <button
                type="button"
                ref={(el) => {
                  items.current[i] = el;
                }}
                className="vv-author-list__open"
                aria-describedby="reorder-hint"
                onClick={() => select(i)}
                onKeyDown={(e) => onKey(e, i)}
              >
                <span className="vv-author-list__title">
                  {i + 1}. {label}
                </span>
                <span className="vv-author-list__meta">
                  {kindLabel(q.kind)} · {q.points ?? "?"} pts
                  {count > 0 && (
                    <span className="vv-author-list__issues">
                      {" "}
                      · {count} {count === 1 ? "issue" : "issues"}
                    </span>
                  )}
                </span>
              </button>
              <span className="vv-author-list__tools">
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Move ${label} up`}
                  disabled={i === 0}
                  onClick={() => move(i, i - 1)}
                >
                  ↑
                </button>
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Move ${label} down`}
                  disabled={i === questions.length - 1}
                  onClick={() => move(i, i + 1)}
                >
                  ↓
                </button>
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Duplicate ${label}`}
                  onClick={() => duplicateQuestion(i)}
                >
                  Copy
                </button>
                <button
                  type="button"
                  className="vv-button vv-button--small vv-button--ghost"
                  aria-label={`Remove ${label}`}
                  onClick={() => removeQuestion(i)}
                >
                  Remove
                </button>
              </span>
            </li>
          );
        })}
      </ol>
      {removed && (
        <p className="vv-notice vv-notice--info" role="status">
          Removed “{removed.question.title || removed.question.id}”.{" "}
          <button type="button" className="vv-button vv-button--small" onClick={undoRemove}>
            Undo
          </button>
        </p>
      )}
      <div className="vv-author-list__add" role="group" aria-label="Add a question">
        {QUESTION_KINDS.map((k) => (
          <button key={k.kind} type="button" className="vv-button vv-button--small" onClick={() => addQuestion(k.kind)}>
            + {k.label}
          </button>
        ))}
        <button
          type="button"
          className="vv-button vv-button--small"
          onClick={() => {
            // The bank copies into the saved draft: save first, so that nothing typed here is overwritten.
            void flush().then(() => setCopying(true));
          }}
        >
          Copy from the question bank…
        </button>
      </div>
      {copying && (
        <CopyQuestionsDialog
          quizId={quizId}
          onCopied={(draft) => {
            adopt(draft);
            setCopying(false);
          }}
          onClose={() => setCopying(false)}
        />
      )}
    </nav>
  );
}
