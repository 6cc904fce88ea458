// The comment library of one question: reusable comments, most used first. Insert puts one into the feedback (the
// rubric panel's of the same question, when one is mounted, and always through `onInsert`) and counts a use; a
// comment is saved from the current feedback or typed here, and can be deleted.
import type { GradingComment } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useId, useState } from "react";
import { bridgeKey, useFeedbackBridge } from "./feedback-bridge.ts";
import { countCommentUse, createComment, deleteComment, fetchComments } from "./rubric-api.ts";
import "./rubric.css";

const why = (err: unknown) => (err instanceof Error ? err.message : String(err));

/** Most used first, then newest: the server's order, kept after a local change. */
const byUses = (list: GradingComment[]) =>
  [...list].sort((a, b) => b.uses - a.uses || b.createdAt.localeCompare(a.createdAt));

export function CommentLibrary(props: { placementId: string; questionId: string; onInsert: (text: string) => void }) {
  const { placementId, questionId } = props;
  const id = useId();
  const libraryKey = bridgeKey(placementId, questionId);
  // Kept with the question they are of, so another question's list never shows while this one loads.
  const [loaded, setLoaded] = useState<{ key: string; comments: GradingComment[] } | null>(null);
  const comments = loaded?.key === libraryKey ? loaded.comments : null;
  const setComments = (update: (list: GradingComment[]) => GradingComment[]) =>
    setLoaded((l) => (l ? { key: l.key, comments: update(l.comments) } : l));
  const [error, setError] = useState<string | null>(null);
  const [text, setText] = useState("");
  const [busy, setBusy] = useState(false);
  const target = useFeedbackBridge((s) => s.targets[libraryKey]);

  const load = useCallback(
    () =>
      fetchComments(placementId, questionId).then(
        ({ comments: list }) => {
          setLoaded({ key: bridgeKey(placementId, questionId), comments: list });
          setError(null);
        },
        (err: unknown) => setError(`The comments could not be loaded: ${why(err)}`),
      ),
    [placementId, questionId],
  );
  useEffect(() => {
    void load();
  }, [load]);

  async function act(work: () => Promise<void>, what: string) {
    setBusy(true);
    setError(null);
    try {
      await work();
    } catch (err) {
      setError(`${what} failed: ${why(err)} Try again.`);
    } finally {
      setBusy(false);
    }
  }

  const insert = (c: GradingComment) =>
    act(async () => {
      target?.insert(c.text);
      props.onInsert(c.text);
      const used = await countCommentUse(placementId, c.id);
      setComments((list) => byUses(list.map((x) => (x.id === used.id ? used : x))));
    }, "Counting the use");

  const save = (value: string) =>
    act(async () => {
      const created = await createComment(placementId, questionId, value.trim());
      setComments((list) => byUses([...list, created]));
      setText("");
    }, "Saving the comment");

  const remove = (c: GradingComment) =>
    act(async () => {
      await deleteComment(placementId, c.id);
      setComments((list) => list.filter((x) => x.id !== c.id));
    }, "Deleting the comment");

  const feedback = target?.feedback.trim() ?? "";
  return (
    <section className="vv-comments" aria-labelledby={`${id}-title`}>
      <h3 id={`${id}-title`}>Comment library</h3>
      {error && (
        <p role="alert" className="vv-admin__error">
          {error}{" "}
          {comments === null && (
            <button type="button" className="vv-button vv-button--small" onClick={() => void load()}>
              Try again
            </button>
          )}
        </p>
      )}
      {comments === null && !error && <p role="status">Loading the comments…</p>}
      {comments?.length === 0 && <p className="vv-muted">No saved comments for this question yet.</p>}
      {comments && comments.length > 0 && (
        <ul className="vv-comments__list">
          {comments.map((c) => (
            <li key={c.id} data-comment={c.id}>
              <p className="vv-comments__text">{c.text}</p>
              <span className="vv-muted">used {c.uses} time(s)</span>{" "}
              <button
                type="button"
                className="vv-button vv-button--small"
                disabled={busy}
                onClick={() => void insert(c)}
              >
                Insert<span className="vv-visually-hidden"> this comment</span>
              </button>{" "}
              <button
                type="button"
                className="vv-button vv-button--small vv-button--ghost"
                disabled={busy}
                onClick={() => void remove(c)}
              >
                Delete<span className="vv-visually-hidden"> this comment</span>
              </button>
            </li>
          ))}
        </ul>
      )}
      {target && (
        <button
          type="button"
          className="vv-button vv-button--small"
          disabled={busy || feedback === ""}
          onClick={() => void save(feedback)}
        >
          Save the current feedback as a comment
        </button>
      )}
      <form
        className="vv-comments__new"
        onSubmit={(e) => {
          e.preventDefault();
          if (text.trim() !== "") void save(text);
        }}
      >
        <label htmlFor={`${id}-new`}>New comment</label>
        <textarea id={`${id}-new`} rows={2} maxLength={10_000} value={text} onChange={(e) => setText(e.target.value)} />
        <button type="submit" className="vv-button vv-button--small" disabled={busy || text.trim() === ""}>
          Save comment
        </button>
      </form>
    </section>
  );
}
