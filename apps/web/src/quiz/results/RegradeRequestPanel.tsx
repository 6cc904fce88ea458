// On a released question of the student's results: their regrade requests with status and staff's reply, and,
// while none is open, a way to ask for one (about the whole question, or one of its criteria) with a message.
// What they typed stays when the server refuses it; the server's message says why.
import {
  REGRADE_MESSAGE_MAX,
  type CriterionResult,
  type RegradeRequest,
  type StudentQuestion,
} from "@volumevisual/quiz-schema";
import { useId, useState, type FormEvent } from "react";
import { askForRegrade } from "../../grading/requests/requests-api.ts";
import { charactersLeft, outcomeWords, STATUS_WORDS } from "../../grading/requests/request-words.ts";
import { formatInstant } from "../intro/format-settings.ts";
import "../../grading/requests/requests.css";

export function RegradeRequestPanel({
  attemptId,
  question,
  label,
  criteria,
  requests,
  onAsked,
}: {
  attemptId: string;
  question: StudentQuestion;
  /** "Q6", for accessible names. */
  label: string;
  criteria: readonly CriterionResult[];
  requests: readonly RegradeRequest[];
  onAsked: () => void;
}) {
  const [asking, setAsking] = useState(false);
  const waiting = requests.some((r) => r.status !== "resolved");
  const choice = question.kind === "single-choice" || question.kind === "multiple-choice";
  return (
    <section className="vv-request-student" aria-label={`Regrade requests for ${label}`}>
      {requests.map((r) => (
        <div key={r.id} className="vv-request-student__item" data-status={r.status}>
          <h3>
            Your regrade request{r.criterionLabel && <> about “{r.criterionLabel}”</>}: {STATUS_WORDS[r.status].student}
          </h3>
          <p className="vv-request-student__asked">
            Asked on {formatInstant(r.createdAt)}: <q>{r.message}</q>
          </p>
          {r.status === "resolved" && (
            <div className="vv-request-student__reply">
              <p>
                <strong>Reply</strong>
                {r.resolvedAt && ` (${formatInstant(r.resolvedAt)})`}: {r.reply}
              </p>
              {outcomeWords(r) && <p data-testid="regrade-outcome">{outcomeWords(r)}.</p>}
            </div>
          )}
        </div>
      ))}
      {!waiting &&
        (asking ? (
          <AskForm
            attemptId={attemptId}
            questionId={question.id}
            label={label}
            criteria={choice ? [] : criteria}
            onDone={() => {
              setAsking(false);
              onAsked();
            }}
            onCancel={() => setAsking(false)}
          />
        ) : (
          <button type="button" className="vv-button vv-button--small" onClick={() => setAsking(true)}>
            Ask for a regrade of {label}…
          </button>
        ))}
    </section>
  );
}

function AskForm({
  attemptId,
  questionId,
  label,
  criteria,
  onDone,
  onCancel,
}: {
  attemptId: string;
  questionId: string;
  label: string;
  criteria: readonly CriterionResult[];
  onDone: () => void;
  onCancel: () => void;
}) {
  const [message, setMessage] = useState("");
  const [criterionId, setCriterionId] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const ids = { message: useId(), criterion: useId(), hint: useId() };
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    setError(null);
    if (!message.trim()) return setError("Write what you would like the course staff to look at again.");
    if (message.trim().length > REGRADE_MESSAGE_MAX)
      return setError(`The message may be at most ${REGRADE_MESSAGE_MAX} characters; shorten it a little.`);
    setBusy(true);
    try {
      await askForRegrade(attemptId, { questionId, criterionId: criterionId || null, message: message.trim() });
      onDone();
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
      setBusy(false);
    }
  };
  return (
    <form
      className="vv-request-student__form"
      aria-label={`Ask for a regrade of ${label}`}
      onSubmit={(e) => void submit(e)}
    >
      {criteria.length > 0 && (
        <>
          <label htmlFor={ids.criterion}>About</label>
          <select id={ids.criterion} value={criterionId} onChange={(e) => setCriterionId(e.target.value)}>
            <option value="">The whole question</option>
            {criteria.map((c) => (
              <option key={c.id} value={c.id}>
                {c.label}
              </option>
            ))}
          </select>
        </>
      )}
      <label htmlFor={ids.message}>Your message</label>
      <textarea
        id={ids.message}
        rows={4}
        value={message}
        maxLength={REGRADE_MESSAGE_MAX + 200}
        aria-describedby={ids.hint}
        onChange={(e) => setMessage(e.target.value)}
      />
      <span id={ids.hint} className="vv-requests__hint">
        {charactersLeft(message, REGRADE_MESSAGE_MAX) ||
          `Say what you think was scored wrongly, and why (at most ${REGRADE_MESSAGE_MAX} characters).`}
      </span>
      {error && (
        <p className="vv-notice vv-notice--error" role="alert">
          {error}
        </p>
      )}
      <div className="vv-requests__buttons">
        <button type="submit" className="vv-button vv-button--primary" disabled={busy}>
          {busy ? "Sending…" : "Send the request"}
        </button>
        <button type="button" className="vv-button vv-button--ghost" onClick={onCancel} disabled={busy}>
          Cancel
        </button>
      </div>
    </form>
  );
}
