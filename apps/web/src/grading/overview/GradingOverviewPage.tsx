// The TA grading dashboard's overview of one placement, /placements/<placementId>/grading: every student by every
// question with each answer's grading state and points (the latest submitted attempt per student), progress per
// question, filters, release by question or for the whole placement, the instructor's switch that lets TAs release,
// the CSV exports and the grade-delivery panel. Question headers and cells open the question-by-question grading
// page. Under anonymous grading TAs see aliases; instructors see names and can hide them.
import { useCallback, useMemo, useState } from "react";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { fetchSessionInfo } from "../../quiz/api/quiz-api.ts";
import { Link } from "../../router/router.tsx";
import { statisticsPath } from "../../router/routes.ts";
import { DeliveriesPanel } from "../deliveries/DeliveriesPanel.tsx";
import { CELL_ORDER, CELL_WORDS } from "./cell-words.ts";
import { exportUrl, fetchGradingOverview, type NamesChoice } from "./overview-api.ts";
import { filterStudents, NO_FILTER, type OverviewFilter } from "./overview-filter.ts";
import { OverviewGrid } from "./OverviewGrid.tsx";
import { ReleaseControls } from "./ReleaseControls.tsx";
import { TaReleaseSwitch } from "./TaReleaseSwitch.tsx";
import "../../placements/placements.css";
import "./overview.css";

const enc = encodeURIComponent;

export default function GradingOverviewPage({ placementId }: { placementId: string }) {
  const [names, setNames] = useState<NamesChoice>("show");
  const [filter, setFilter] = useState<OverviewFilter>(NO_FILTER);
  const [releases, setReleases] = useState(0);
  const fetcher = useCallback(
    (signal: AbortSignal) => fetchGradingOverview(placementId, names, signal),
    [placementId, names],
  );
  const remote = useRemote(fetcher);
  const session = useRemote(useCallback(() => fetchSessionInfo(), []));
  const o = remote.data;
  const shown = useMemo(() => (o ? filterStudents(o.students, filter) : []), [o, filter]);

  if (!o)
    return (
      <main id="main" className="vv-page vv-admin">
        {remote.error ? (
          <>
            <h1>The grading overview could not be opened</h1>
            <p role="alert">{remote.error}</p>
            <p>
              This page is for the course&apos;s instructors and teaching assistants. Open the quiz from your course in
              the LMS, or <a href="/sign-in">sign in</a>, then{" "}
              <button type="button" className="vv-button vv-button--small" onClick={() => void remote.reload()}>
                try again
              </button>
              .
            </p>
          </>
        ) : (
          <p role="status">Loading the grading overview…</p>
        )}
      </main>
    );

  const instructor = session.data?.role === "instructor";
  return (
    <main id="main" className="vv-page vv-admin vv-overview">
      <h1>Grading: {o.placement.title || o.placement.quizTitle}</h1>
      <p className="vv-admin__lead">
        {o.placement.quizTitle}: {o.questions.length} questions, {o.placement.maxScore} points.{" "}
        <Link href={`/placements/${enc(placementId)}/settings`}>Quiz settings</Link> ·{" "}
        <Link href={`/placements/${enc(placementId)}/regrade-requests`}>Regrade requests</Link> ·{" "}
        <Link href={statisticsPath(placementId)}>Statistics</Link>
      </p>
      <p>
        Each row is the student&apos;s <strong>latest submitted attempt</strong> (its number is in the row); students on
        the LMS roster who never started are listed as &ldquo;not started&rdquo;. {o.counts.students} students:{" "}
        {o.counts.submitted} submitted, {o.counts.inProgress} still working, {o.counts.notStarted} not started.
      </p>
      {remote.error && (
        <p role="alert" className="vv-notice vv-notice--error">
          Could not refresh: {remote.error}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void remote.reload()}>
            Try again
          </button>
        </p>
      )}
      {instructor && <TaReleaseSwitch value={o.release.taCanRelease} onChanged={() => void remote.reload()} />}
      {o.names.anonymousGrading &&
        (o.names.canToggle ? (
          <p className="vv-overview__switch">
            <label>
              <input
                type="checkbox"
                checked={names === "hide"}
                onChange={(e) => setNames(e.target.checked ? "hide" : "show")}
              />{" "}
              Hide names (grading is anonymous for TAs in this quiz)
            </label>
          </p>
        ) : (
          <p className="vv-notice vv-notice--info">Grading is anonymous: students are shown by alias.</p>
        ))}

      <section className="vv-admin__section" aria-labelledby="progress-heading">
        <h2 id="progress-heading">Progress per question</h2>
        <p className="vv-muted">
          Reviewed: scored by a person, the grader&apos;s score accepted by a person, or nothing to review (choice
          questions, unanswered questions).
        </p>
        <ul className="vv-overview__progress">
          {o.questions.map((q) => (
            <li key={q.id} data-question={q.id}>
              <Link href={`/placements/${enc(placementId)}/grading/${enc(q.id)}`}>Q{q.number}</Link>: {q.reviewed} of{" "}
              {q.total} reviewed
              {q.needsReview > 0 && `, ${q.needsReview} need${q.needsReview === 1 ? "s" : ""} review`}
              {q.failed > 0 && `, ${q.failed} failed`}
              {q.released > 0 && `, ${q.released} released`}
            </li>
          ))}
        </ul>
      </section>

      <ReleaseControls
        placementId={placementId}
        overview={o}
        onReleased={() => {
          void remote.reload();
          setReleases((n) => n + 1);
        }}
      />

      <section className="vv-admin__section" aria-labelledby="grid-heading">
        <h2 id="grid-heading">Students</h2>
        <fieldset className="vv-overview__filters">
          <legend>Show</legend>
          <label>
            <input
              type="checkbox"
              checked={filter.needsReview}
              onChange={(e) => setFilter({ ...filter, needsReview: e.target.checked })}
            />{" "}
            needing review
          </label>
          <label>
            <input
              type="checkbox"
              checked={filter.failed}
              onChange={(e) => setFilter({ ...filter, failed: e.target.checked })}
            />{" "}
            with failed grading
          </label>
          <label>
            Release{" "}
            <select
              value={filter.release}
              onChange={(e) => setFilter({ ...filter, release: e.target.value as OverviewFilter["release"] })}
            >
              <option value="all">any</option>
              <option value="released">released</option>
              <option value="not_released">not released</option>
            </select>
          </label>
          <span role="status" className="vv-muted">
            {shown.length} of {o.students.length} students shown
          </span>
        </fieldset>
        <ul className="vv-overview__legend" aria-label="What the marks mean">
          {CELL_ORDER.map((s) => (
            <li key={s} className={`vv-overview__cell--${s}`}>
              <span className="vv-overview__mark" aria-hidden="true">
                {CELL_WORDS[s].mark}
              </span>{" "}
              {CELL_WORDS[s].words} ({o.counts.cells[s] ?? 0})
            </li>
          ))}
          <li>
            <span className="vv-overview__released" aria-hidden="true">
              ✓
            </span>{" "}
            released to the student
          </li>
        </ul>
        {shown.length === 0 ? (
          <p className="vv-muted">No student matches these filters.</p>
        ) : (
          <OverviewGrid placementId={placementId} overview={o} students={shown} />
        )}
      </section>

      <section className="vv-admin__section" aria-labelledby="exports-heading">
        <h2 id="exports-heading">Exports</h2>
        <ul>
          <li>
            <a href={exportUrl(placementId, "scores", names)} download>
              Scores per student and question (CSV)
            </a>
          </li>
          <li>
            {o.names.hidden && !o.names.canToggle ? (
              <span className="vv-muted">
                The gradebook CSV names students: instructors only under anonymous grading.
              </span>
            ) : (
              <a href={exportUrl(placementId, "gradebook", names)} download>
                Gradebook for an LMS without grade passback (CSV)
              </a>
            )}
          </li>
        </ul>
      </section>

      <DeliveriesPanel
        placementId={placementId}
        gradePassback={o.gradePassback}
        canRetry={instructor}
        namesHidden={o.names.hidden && !o.names.canToggle}
        refreshKey={releases}
      />
    </main>
  );
}
