// A TA's (or, for an escalated request, the instructor's) answer to one regrade request: a reply, and optionally a
// new score for the question or for the criterion the student named. Nothing typed is lost when the server refuses.
import { REGRADE_MESSAGE_MAX, type ResolveRegradeRequest, type StaffRegradeRequest } from "@volumevisual/quiz-schema";
import { useId, useState, type FormEvent } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { charactersLeft } from "./request-words.ts";

type Target = "keep" | "question" | "criterion";

export function ResolveForm({
  request,
  label,
  onSubmit,
}: {
  request: StaffRegradeRequest;
  /** The question's title, for accessible names ("Q6"). */
  label: string;
  onSubmit: (body: ResolveRegradeRequest) => Promise<void>;
}) {
  const [reply, setReply] = useState("");
  const [target, setTarget] = useState<Target>("keep");
  const [points, setPoints] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const ids = { reply: useId(), points: useId(), hint: useId() };
  const max = target === "criterion" ? (request.criterionScore?.maxPoints ?? 0) : request.score.maxPoints;

  const submit = async (e: FormEvent) => {
    e.preventDefault();
    setError(null);
    if (!reply.trim()) return setError("Write a reply to the student first.");
    if (reply.trim().length > REGRADE_MESSAGE_MAX)
      return setError(`The reply may be at most ${REGRADE_MESSAGE_MAX} characters.`);
    let body: ResolveRegradeRequest = { reply: reply.trim() };
    if (target !== "keep") {
      const n = Number(points);
      if (points.trim() === "" || !Number.isFinite(n) || n < 0 || n > max)
        return setError(`Give the new points as a number from 0 to ${formatPoints(max)}.`);
      body = { ...body, score: { target, points: n } };
    }
    setBusy(true);
    try {
      await onSubmit(body);
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
    } finally {
      setBusy(false);
    }
  };

  return (
    <form className="vv-requests__form" aria-label={`Resolve the request on ${label}`} onSubmit={(e) => void submit(e)}>
      <label htmlFor={ids.reply}>Reply to the student</label>
      <textarea
        id={ids.reply}
        rows={3}
        value={reply}
        maxLength={REGRADE_MESSAGE_MAX + 200}
        aria-describedby={ids.hint}
        onChange={(e) => setReply(e.target.value)}
      />
      <span id={ids.hint} className="vv-requests__hint">
        {charactersLeft(reply, REGRADE_MESSAGE_MAX) || "The student reads this with the score."}
      </span>
      <fieldset className="vv-requests__score">
        <legend>Score</legend>
        <label>
          <input
            type="radio"
            name={`${ids.points}-target`}
            checked={target === "keep"}
            onChange={() => setTarget("keep")}
          />{" "}
          Keep the score ({request.score.points === null ? "not scored" : formatPoints(request.score.points)} of{" "}
          {formatPoints(request.score.maxPoints)})
        </label>
        <label>
          <input
            type="radio"
            name={`${ids.points}-target`}
            checked={target === "question"}
            onChange={() => setTarget("question")}
          />{" "}
          New score for the question
        </label>
        {request.criterionScore && (
          <label>
            <input
              type="radio"
              name={`${ids.points}-target`}
              checked={target === "criterion"}
              onChange={() => setTarget("criterion")}
            />{" "}
            New score for “{request.criterionLabel}” (now {formatPoints(request.criterionScore.points)} of{" "}
            {formatPoints(request.criterionScore.maxPoints)})
          </label>
        )}
        {target !== "keep" && (
          <label htmlFor={ids.points} className="vv-requests__points">
            New points (0 to {formatPoints(max)}){" "}
            <input
              id={ids.points}
              type="number"
              min={0}
              max={max}
              step="any"
              inputMode="decimal"
              value={points}
              onChange={(e) => setPoints(e.target.value)}
            />
          </label>
        )}
      </fieldset>
      {error && (
        <p className="vv-notice vv-notice--error" role="alert">
          {error}
        </p>
      )}
      <button type="submit" className="vv-button vv-button--primary" disabled={busy}>
        {busy ? "Resolving…" : "Resolve"}
      </button>
    </form>
  );
}

/** Passing an open request to the instructor, with a note they read. */
export function EscalateForm({ label, onSubmit }: { label: string; onSubmit: (note: string) => Promise<void> }) {
  const [open, setOpen] = useState(false);
  const [note, setNote] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const id = useId();
  if (!open)
    return (
      <button type="button" className="vv-button" onClick={() => setOpen(true)}>
        Pass to the instructor…
      </button>
    );
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    setError(null);
    if (!note.trim()) return setError("Write a note for the instructor first.");
    setBusy(true);
    try {
      await onSubmit(note.trim());
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
    } finally {
      setBusy(false);
    }
  };
  return (
    <form
      className="vv-requests__form"
      aria-label={`Escalate the request on ${label}`}
      onSubmit={(e) => void submit(e)}
    >
      <label htmlFor={id}>Note for the instructor</label>
      <textarea
        id={id}
        rows={2}
        value={note}
        maxLength={REGRADE_MESSAGE_MAX}
        onChange={(e) => setNote(e.target.value)}
      />
      {error && (
        <p className="vv-notice vv-notice--error" role="alert">
          {error}
        </p>
      )}
      <div className="vv-requests__buttons">
        <button type="submit" className="vv-button" disabled={busy}>
          {busy ? "Escalating…" : "Escalate"}
        </button>
        <button type="button" className="vv-button vv-button--ghost" onClick={() => setOpen(false)}>
          Cancel
        </button>
      </div>
    </form>
  );
}
