// The answers the automatic grader could not grade (GradingStatus.failedJobs): who, which question, why in words,
// the grader's detail and its tries, each with Retry (POST /api/grading-jobs/:jobId/retry), and Retry all
// (POST /api/placements/:id/grading/retry).
import type { GradingStatus } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { retryGradingJob, retryPlacementGrading } from "../../quiz/api/quiz-api.ts";
import { failureWords, triesText } from "./failure-words.ts";
import { TableHead } from "../../lib/dom/TableHead.tsx";

export function FailedJobs(props: {
  placementId: string;
  failed: number;
  jobs: GradingStatus["failedJobs"];
  titleOf: (questionId: string) => string;
  onRetried: () => void;
}) {
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);

  async function retry(work: () => Promise<{ retried: number }>) {
    setBusy(true);
    setResult(null);
    try {
      const { retried } = await work();
      setResult({ ok: true, text: `${retried} ${retried === 1 ? "answer" : "answers"} queued for grading again.` });
      props.onRetried();
    } catch (err) {
      setResult({ ok: false, text: `Not retried: ${err instanceof Error ? err.message : String(err)}` });
    } finally {
      setBusy(false);
    }
  }

  return (
    <div className="vv-grading__failed">
      <h3>Answers the grader could not grade</h3>
      <p>
        <button
          type="button"
          className="vv-button"
          disabled={busy || props.jobs.length === 0}
          onClick={() => void retry(() => retryPlacementGrading(props.placementId))}
        >
          Retry all
        </button>{" "}
        <span role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
          {result?.text}
        </span>
      </p>
      {props.failed > props.jobs.length && (
        <p className="vv-muted">
          Showing {props.jobs.length} of {props.failed}; Retry all retries every one.
        </p>
      )}
      <div className="vv-admin__scroll">
        <table className="vv-admin__table">
          <TableHead columns={["Student", "Question", "Why", "Detail", "Tries"]} actions />
          <tbody>
            {props.jobs.map((f) => (
              <tr key={f.job.id} data-job={f.job.id} data-attempt={f.attemptId}>
                <th scope="row">{f.student.displayName}</th>
                <td>{props.titleOf(f.questionId)}</td>
                <td>{failureWords(f.job.reason)}</td>
                <td>
                  <span className="vv-grading__detail">{f.job.detail ?? "—"}</span>
                </td>
                <td>{triesText(f.job)}</td>
                <td className="vv-admin__actions">
                  <button
                    type="button"
                    className="vv-button vv-button--small"
                    disabled={busy}
                    onClick={() => void retry(() => retryGradingJob(f.job.id))}
                  >
                    Retry
                  </button>
                </td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </div>
  );
}
