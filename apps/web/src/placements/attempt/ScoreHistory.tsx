// Every change of one question's score (GET /api/attempts/:id/questions/:questionId/history), loaded when the
// disclosure is opened and again whenever the score changes while it is open (`version`).
import type { ScoreChange } from "@volumevisual/quiz-schema";
import { useEffect, useState } from "react";
import { fetchScoreHistory } from "../../quiz/api/quiz-api.ts";
import { changeActor, changeText } from "./history-words.ts";

const when = (iso: string) => new Date(iso).toLocaleString(undefined, { dateStyle: "medium", timeStyle: "medium" });

export function ScoreHistory(props: { attemptId: string; questionId: string; label: string; version: string }) {
  const [open, setOpen] = useState(false);
  const [changes, setChanges] = useState<ScoreChange[] | null>(null);
  const [error, setError] = useState<string | null>(null);
  const { attemptId, questionId, version } = props;

  useEffect(() => {
    if (!open) return;
    const abort = new AbortController();
    fetchScoreHistory(attemptId, questionId, abort.signal).then(
      (list) => {
        setChanges(list);
        setError(null);
      },
      (err: unknown) => {
        if (!abort.signal.aborted) setError(err instanceof Error ? err.message : String(err));
      },
    );
    return () => abort.abort();
  }, [open, attemptId, questionId, version]);

  return (
    <details className="vv-admin__history" onToggle={(e) => setOpen(e.currentTarget.open)}>
      <summary>Score history</summary>
      {error && <p role="alert">The score history could not be loaded: {error}</p>}
      {open && !error && changes === null && <p role="status">Loading the changes…</p>}
      {changes?.length === 0 && <p className="vv-muted">The score has not changed yet.</p>}
      {changes && changes.length > 0 && (
        <table className="vv-admin__table">
          <caption className="vv-visually-hidden">Score history of {props.label}</caption>
          <thead>
            <tr>
              <th scope="col">When</th>
              <th scope="col">Who or what</th>
              <th scope="col">Change</th>
              <th scope="col">Why</th>
            </tr>
          </thead>
          <tbody>
            {changes.map((c, i) => (
              <tr key={`${c.at}-${i}`}>
                <td>
                  <time dateTime={c.at}>{when(c.at)}</time>
                </td>
                <td>{changeActor(c)}</td>
                <td>{changeText(c)}</td>
                <td>{c.reason}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    </details>
  );
}
