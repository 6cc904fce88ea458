// Every student's attempts at this placement (GET /api/placements/:id/attempts), with what staff do to them:
// grade (the grader's results and by hand), release the scores (one attempt, or every fully graded one), and close
// a running attempt.
import type { Quiz, StaffAttempt } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { closeAttempt, releaseAttempt, releasePlacement } from "../quiz/api/quiz-api.ts";
import { formatPoints } from "../lib/format/numbers.ts";
import { formatInstant } from "../quiz/intro/format-settings.ts";
import { AttemptGrader } from "./AttemptGrader.tsx";
import { gradingText, statusText } from "./attempt-status.ts";
import { TableHead } from "../lib/dom/TableHead.tsx";

const when = (iso: string | null) => (iso ? formatInstant(iso) : "—");

export function AttemptsSection(props: {
  placementId: string;
  quiz: Quiz;
  attempts: StaffAttempt[];
  onChanged: () => void;
}) {
  const [open, setOpen] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);

  async function act(work: () => Promise<string>) {
    setBusy(true);
    setResult(null);
    try {
      setResult({ ok: true, text: await work() });
      props.onChanged();
    } catch (err) {
      setResult({ ok: false, text: err instanceof Error ? err.message : String(err) });
    } finally {
      setBusy(false);
    }
  }

  const releaseText = (r: { released: string[]; notReleased: { reason: string }[] }) => {
    const parts = [`${r.released.length} attempt(s) released`];
    if (r.notReleased.length > 0)
      parts.push(`${r.notReleased.length} not yet: ${[...new Set(r.notReleased.map((n) => n.reason))].join("; ")}`);
    return `${parts.join("; ")}.`;
  };

  const openAttempt = props.attempts.find((a) => a.id === open) ?? null;
  return (
    <section className="vv-admin__section" aria-labelledby="attempts-heading">
      <h2 id="attempts-heading">Attempts</h2>
      {props.attempts.length === 0 ? (
        <p className="vv-muted">No student has started this quiz yet.</p>
      ) : (
        <>
          <p>
            <button
              type="button"
              className="vv-button"
              disabled={busy}
              onClick={() => void act(async () => releaseText(await releasePlacement(props.placementId)))}
            >
              Release every graded attempt
            </button>{" "}
            <span role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
              {result?.text}
            </span>
          </p>
          <div className="vv-admin__scroll">
            <table className="vv-admin__table">
              <TableHead
                columns={["Student", "Attempt", "Status", "Started", "Deadline", "Submitted", "Grading", "Score"]}
                actions
              />
              <tbody>
                {props.attempts.map((a) => (
                  <tr key={a.id} data-attempt={a.id} aria-current={a.id === open ? "true" : undefined}>
                    <th scope="row">{a.student.displayName}</th>
                    <td>{a.number}</td>
                    <td>{statusText(a)}</td>
                    <td>{when(a.startedAt)}</td>
                    <td>{a.deadlineAt ? when(a.deadlineAt) : "none"}</td>
                    <td>{when(a.submittedAt)}</td>
                    <td>{gradingText(a)}</td>
                    <td>{a.score === null ? "—" : `${formatPoints(a.score)} / ${formatPoints(a.maxScore)}`}</td>
                    <td className="vv-admin__actions">
                      <button
                        type="button"
                        className="vv-button vv-button--small"
                        aria-expanded={a.id === open}
                        aria-label={`${a.status === "in_progress" ? "View" : "Grade"} ${a.student.displayName}'s attempt ${a.number}`}
                        onClick={() => setOpen(a.id === open ? null : a.id)}
                      >
                        {a.status === "in_progress" ? "View" : "Grade"}
                      </button>
                      {a.status === "submitted" && !a.releasedAt && a.gradingState === "graded" && (
                        <button
                          type="button"
                          className="vv-button vv-button--small"
                          disabled={busy}
                          aria-label={`Release ${a.student.displayName}'s attempt ${a.number}`}
                          onClick={() => void act(async () => releaseText(await releaseAttempt(a.id)))}
                        >
                          Release
                        </button>
                      )}
                      {a.status === "in_progress" && (
                        <button
                          type="button"
                          className="vv-button vv-button--small"
                          disabled={busy}
                          aria-label={`Close ${a.student.displayName}'s running attempt`}
                          onClick={() =>
                            void act(async () => {
                              await closeAttempt(a.id);
                              return `${a.student.displayName}'s attempt is submitted.`;
                            })
                          }
                        >
                          Close
                        </button>
                      )}
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </>
      )}
      {openAttempt && (
        <AttemptGrader
          key={openAttempt.id}
          attempt={openAttempt}
          onChanged={props.onChanged}
          onClose={() => setOpen(null)}
        />
      )}
    </section>
  );
}
