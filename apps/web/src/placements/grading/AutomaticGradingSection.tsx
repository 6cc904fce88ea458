// The automatic grader at work on this placement (GET /api/placements/:id/grading, polled by use-grading-status.ts
// while anything waits or runs): how many answers wait, are being graded, failed and were done in the last hour; a
// warning when answers wait and no grading worker is alive; the last hour's timings as a plot; the failed answers
// with Retry.
import type { GradingStatus } from "@volumevisual/quiz-schema";
import { FailedJobs } from "./FailedJobs.tsx";
import { TimingsPlot } from "./TimingsPlot.tsx";
import type { GradingStatusState } from "./use-grading-status.ts";

function Counts({ status }: { status: GradingStatus }) {
  const items: [string, number, string][] = [
    ["Waiting", status.queued, "queued"],
    ["Being graded", status.running, "running"],
    ["Failed", status.failed, "failed"],
    ["Done in the last hour", status.doneLastHour, "done"],
  ];
  return (
    <dl className="vv-grading__counts">
      {items.map(([label, n, key]) => (
        <div key={key} data-count={key}>
          <dt>{label}</dt>
          <dd>{n}</dd>
        </div>
      ))}
    </dl>
  );
}

export function AutomaticGradingSection(props: {
  placementId: string;
  grading: GradingStatusState;
  titleOf: (questionId: string) => string;
}) {
  const { status, error, reload } = props.grading;
  return (
    <section className="vv-admin__section" aria-labelledby="grading-heading">
      <h2 id="grading-heading">Automatic grading</h2>
      <p className="vv-muted">
        The grader renders every submitted rendering answer again and scores it against its rubric. Its scores wait for
        release like any other, and a person&apos;s score stands over the grader&apos;s.
      </p>
      {error && <p role="alert">The grading queue could not be loaded: {error}</p>}
      {!status && !error && <p role="status">Loading the grading queue…</p>}
      {status && (
        <>
          <Counts status={status} />
          {status.queued > 0 && status.workersAlive === 0 ? (
            <p className="vv-notice vv-notice--error" role="alert">
              No grading worker is running: start one with <code>npm run grader</code>, or set{" "}
              <code>GRADER_WORKERS</code>.
            </p>
          ) : (
            <p className="vv-muted">
              {status.workersAlive === 0
                ? "No grading worker is running."
                : `${status.workersAlive} grading ${status.workersAlive === 1 ? "worker is" : "workers are"} running.`}{" "}
              <button type="button" className="vv-button vv-button--small" onClick={() => void reload()}>
                Refresh
              </button>
            </p>
          )}
          {status.lastHour ? (
            <TimingsPlot lastHour={status.lastHour} answers={status.doneLastHour} />
          ) : (
            <p className="vv-muted">No answer was graded in the last hour, so there are no timings to show.</p>
          )}
          {status.failed > 0 && (
            <FailedJobs
              placementId={props.placementId}
              failed={status.failed}
              jobs={status.failedJobs}
              titleOf={props.titleOf}
              onRetried={() => void reload()}
            />
          )}
        </>
      )}
    </section>
  );
}
