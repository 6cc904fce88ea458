// The grade-delivery panel of the grading overview: per student, whether the LMS has their grade (delivered,
// unchanged, pending, failed), every try with the LMS's HTTP status and message, and "Retry now" (instructors:
// the route is theirs). A placement whose LMS offers no grade service, or a course without an LMS, says so and
// points at the gradebook CSV. Refreshed every 5 s while a grade waits.
import type { GradeDeliveryStudent } from "@volumevisual/quiz-schema";
import { useCallback, useId, useState } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { usePolling } from "../../lib/poll/use-polling.ts";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { formatInstant } from "../../quiz/intro/format-settings.ts";
import { fetchGradeDeliveries, retryGradeDeliveries } from "./deliveries-api.ts";
import { DELIVERY_WORDS, deliveryState } from "./delivery-state.ts";

export const DELIVERY_POLL_MS = 5000;

function Tries({ s }: { s: GradeDeliveryStudent }) {
  if (s.history.length === 0) return <span className="vv-muted">no try yet</span>;
  return (
    <details>
      <summary>
        {s.history.length} tr{s.history.length === 1 ? "y" : "ies"}
      </summary>
      <ol className="vv-deliveries__tries">
        {s.history.map((t, i) => (
          <li key={`${t.at}-${i}`}>
            {formatInstant(t.at)}: {t.outcome}
            {t.httpStatus !== null && ` (HTTP ${t.httpStatus})`}
            {t.message && `: ${t.message}`}
          </li>
        ))}
      </ol>
    </details>
  );
}

export function DeliveriesPanel(props: {
  placementId: string;
  gradePassback: "ags" | "no_ags" | "no_lms";
  canRetry: boolean;
  /** Under anonymous grading the panel (which names students) is for instructors only. */
  namesHidden: boolean;
  /** Changes after each release, which queues grades: the panel asks again. */
  refreshKey: number;
}) {
  const { placementId, refreshKey } = props;
  const fetcher = useCallback(
    (signal: AbortSignal) => (void refreshKey, fetchGradeDeliveries(placementId, signal)),
    [placementId, refreshKey],
  );
  const remote = useRemote(fetcher);
  const waiting = remote.data?.students.some((s) => s.state === "waiting" || s.state === "retrying") ?? false;
  usePolling(props.gradePassback === "ags" && waiting, DELIVERY_POLL_MS, remote.reload);
  const [retry, setRetry] = useState<{ busy: boolean; text: string; ok: boolean } | null>(null);
  const reasonId = useId();

  let body;
  if (props.gradePassback === "no_lms")
    body = <p>This course was not opened from an LMS, so no grades are sent anywhere. Use the gradebook CSV below.</p>;
  else if (props.gradePassback === "no_ags")
    body = (
      <p>
        The LMS offers no grade service (LTI Assignment and Grade Services) for this link, so grades are not sent to it.
        Download the gradebook CSV below and import it into the LMS.
      </p>
    );
  else if (props.namesHidden)
    body = <p>Grading is anonymous here: the grade deliveries name students, so only instructors see them.</p>;
  else if (remote.error)
    body = (
      <p role="alert" className="vv-admin__error">
        The grade deliveries could not be loaded: {remote.error}{" "}
        <button type="button" className="vv-button vv-button--small" onClick={() => void remote.reload()}>
          Try again
        </button>
      </p>
    );
  else if (!remote.data) body = <p role="status">Loading the grade deliveries…</p>;
  else
    body = (
      <>
        <p>
          {remote.data.lms.platform ? `Grades go to ${remote.data.lms.platform}` : "Grades go to the LMS"} when they are
          released.{" "}
          <button
            type="button"
            className="vv-button vv-button--small"
            disabled={!props.canRetry || retry?.busy === true}
            {...(!props.canRetry && { "aria-describedby": reasonId })}
            onClick={() => {
              setRetry({ busy: true, text: "Asking the LMS again…", ok: true });
              retryGradeDeliveries(props.placementId).then(
                (r) => {
                  setRetry({ busy: false, ok: true, text: `${r.queued} grade(s) sent again now.` });
                  void remote.reload();
                },
                (err: unknown) =>
                  setRetry({ busy: false, ok: false, text: err instanceof Error ? err.message : String(err) }),
              );
            }}
          >
            Retry now
          </button>{" "}
          {!props.canRetry && (
            <span id={reasonId} className="vv-muted">
              Only instructors can retry.
            </span>
          )}
          <span role="status" className={retry && !retry.ok ? "vv-admin__error" : ""}>
            {retry?.text}
          </span>
        </p>
        {remote.data.students.length === 0 ? (
          <p className="vv-muted">No grade has been released or submitted for the LMS yet.</p>
        ) : (
          <div className="vv-admin__scroll">
            <table className="vv-admin__table vv-deliveries">
              <thead>
                <tr>
                  <th scope="col">Student</th>
                  <th scope="col">State</th>
                  <th scope="col">Grade sent</th>
                  <th scope="col">Tries</th>
                </tr>
              </thead>
              <tbody>
                {remote.data.students.map((s) => {
                  const state = deliveryState(s);
                  return (
                    <tr key={s.student.id} data-delivery={state}>
                      <th scope="row">{s.student.displayName}</th>
                      <td>
                        {DELIVERY_WORDS[state]}
                        {state === "failed" && s.lastError && <div className="vv-admin__error">{s.lastError}</div>}
                        {state === "failed" && s.nextAttemptAt && (
                          <div className="vv-muted">next try {formatInstant(s.nextAttemptAt)}</div>
                        )}
                      </td>
                      <td>
                        {s.scoreGiven === null
                          ? `no score (${s.gradingProgress})`
                          : `${formatPoints(s.scoreGiven)} / ${formatPoints(s.scoreMaximum)}`}
                      </td>
                      <td>
                        <Tries s={s} />
                      </td>
                    </tr>
                  );
                })}
              </tbody>
            </table>
          </div>
        )}
      </>
    );
  return (
    <section className="vv-admin__section" aria-labelledby="deliveries-heading">
      <h2 id="deliveries-heading">Grades in the LMS</h2>
      {body}
    </section>
  );
}
