// Every saved version of one answer for the grading page: a slider (arrow keys, Home, End) through the saves with
// each one's time ("v7 of 12, 14:03:22, +2 min") and what it changed, a small plot of the saves over time, and, in
// words, why the submitted answer may have appeared all at once. `onChange` gets the chosen save, or null for the
// latest (the submitted answer), so the page can show the chosen parameters in its live renderer.
import type { AnswerRevision, AnswerRevisionList } from "@volumevisual/quiz-schema";
import { useEffect, useId, useRef, useState } from "react";
import { fetchRevisions } from "./revisions-api.ts";
import { changesLine, revisionLabel } from "./revision-words.ts";
import { RevisionPlot } from "./RevisionPlot.tsx";
import "./revisions.css";

export interface SelectedRevision {
  version: number;
  savedAt: string;
  value: unknown;
}

/** What was loaded, for which answer (`key`): a state of another key is shown as loading. */
type State =
  | { key: string; status: "loading" }
  | { key: string; status: "error"; message: string }
  | { key: string; status: "ready"; list: AnswerRevisionList };

export function AnswerRevisionSlider({
  attemptId,
  questionId,
  onChange,
}: {
  attemptId: string;
  questionId: string;
  onChange: (revision: SelectedRevision | null) => void;
}) {
  const [reload, setReload] = useState(0);
  const key = `${attemptId}/${questionId}/${reload}`;
  const [loaded, setLoaded] = useState<State>({ key: "", status: "loading" });
  const state: State = loaded.key === key ? loaded : { key, status: "loading" };
  const [index, setIndex] = useState(0);
  const sliderId = useId();
  const onChangeRef = useRef(onChange);
  useEffect(() => {
    onChangeRef.current = onChange;
  }, [onChange]);
  const chosenRef = useRef(false);

  useEffect(() => {
    const abort = new AbortController();
    // Another answer: whatever was chosen for the last one no longer applies.
    if (chosenRef.current) {
      chosenRef.current = false;
      onChangeRef.current(null);
    }
    fetchRevisions(attemptId, questionId, abort.signal).then(
      (list) => {
        setIndex(Math.max(0, list.revisions.length - 1));
        setLoaded({ key, status: "ready", list });
      },
      (err: unknown) => {
        if (abort.signal.aborted) return;
        setLoaded({ key, status: "error", message: err instanceof Error ? err.message : String(err) });
      },
    );
    return () => abort.abort();
  }, [attemptId, questionId, key]);

  if (state.status === "loading")
    return (
      <section className="vv-revisions" aria-label="Saved versions">
        <p role="status">Loading the saved versions…</p>
      </section>
    );
  if (state.status === "error")
    return (
      <section className="vv-revisions" aria-label="Saved versions">
        <p className="vv-notice vv-notice--error" role="alert">
          The saved versions could not be loaded: {state.message}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => setReload((n) => n + 1)}>
            Try again
          </button>
        </p>
      </section>
    );

  const { revisions, allAtOnce } = state.list;
  if (revisions.length === 0)
    return (
      <section className="vv-revisions" aria-label="Saved versions">
        <p>No saved versions: the student never saved an answer to this question.</p>
      </section>
    );
  const last = revisions.length - 1;
  const current: AnswerRevision = revisions[index] ?? revisions[last]!;
  const label = revisionLabel(revisions, index);

  const select = (next: number) => {
    const i = Math.min(last, Math.max(0, next));
    setIndex(i);
    const r = revisions[i]!;
    chosenRef.current = i !== last;
    onChangeRef.current(i === last ? null : { version: r.version, savedAt: r.savedAt, value: r.value });
  };

  return (
    <section className="vv-revisions" aria-label="Saved versions">
      <div className="vv-revisions__head">
        <label htmlFor={sliderId}>Saved version</label>
        <output htmlFor={sliderId} className="vv-revisions__label" aria-live="polite">
          {label}
          {index === last && " (submitted)"}
        </output>
      </div>
      <div className="vv-revisions__controls">
        <input
          id={sliderId}
          type="range"
          min={1}
          max={revisions.length}
          step={1}
          value={index + 1}
          disabled={revisions.length === 1}
          aria-valuetext={label}
          onChange={(e) => select(Number(e.target.value) - 1)}
        />
        <button
          type="button"
          className="vv-button vv-button--small"
          disabled={index === last}
          onClick={() => select(last)}
        >
          Show the submitted answer
        </button>
      </div>
      <p className="vv-revisions__changes" data-testid="revision-changes">
        <span className="vv-visually-hidden">What this save changed: </span>
        {changesLine(current, index === 0)}
      </p>
      <RevisionPlot revisions={revisions} selected={index} flaggedLast={allAtOnce !== null} onSelect={select} />
      {allAtOnce && (
        <p className="vv-notice vv-notice--info vv-revisions__flag" data-rule={allAtOnce.rule}>
          <strong>Appeared all at once.</strong> {allAtOnce.message}
        </p>
      )}
    </section>
  );
}
