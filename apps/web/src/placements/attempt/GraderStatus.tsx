// The automatic grader's state for one answer, said plainly (grader-state.ts), with a Retry button when its job
// failed (POST /api/grading-jobs/:jobId/retry); after a retry the attempt is reloaded, and refreshed until the job
// is done.
import { useState } from "react";
import { retryGradingJob } from "../../quiz/api/quiz-api.ts";
import type { GraderState } from "./grader-state.ts";

export function GraderStatus({ state, onRetried }: { state: GraderState; onRetried: () => void }) {
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);

  async function retry(jobId: string) {
    setBusy(true);
    setError(null);
    try {
      await retryGradingJob(jobId);
      onRetried();
    } catch (err) {
      setError(`Not retried: ${err instanceof Error ? err.message : String(err)}`);
    } finally {
      setBusy(false);
    }
  }

  return (
    <div className="vv-grader-state" data-grader-state={state.kind}>
      <p className="vv-grader-state__text">{state.text}</p>
      {state.detail && <p className="vv-grader-state__detail">{state.detail}</p>}
      {state.kind === "failed" && (
        <p>
          <button
            type="button"
            className="vv-button vv-button--small"
            disabled={busy}
            onClick={() => void retry(state.jobId)}
          >
            Retry
          </button>{" "}
          {error && (
            <span role="alert" className="vv-admin__error">
              {error}
            </span>
          )}
        </p>
      )}
    </div>
  );
}
