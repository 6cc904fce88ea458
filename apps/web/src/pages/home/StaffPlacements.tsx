// Teaching assistants' and instructors' home: the course's placed quizzes with the way to grade each (the grading
// dashboard), its regrade requests and statistics, and for instructors its settings, authoring, and placing a
// quiz without an LMS (placements/PlaceQuizForm.tsx).
import type { Placement, SessionInfo } from "@volumevisual/quiz-schema";
import { PlaceQuizForm } from "../../placements/PlaceQuizForm.tsx";
import { Link } from "../../router/router.tsx";
import {
  authoringPath,
  gradingOverviewPath,
  placementSettingsPath,
  quizPath,
  regradeRequestsPath,
  statisticsPath,
} from "../../router/routes.ts";
import { formatDue } from "./format-due.ts";
import { LmsHowTo } from "./LmsHowTo.tsx";
import type { PlacementsState } from "./use-placements.ts";

function Row({ p, instructor }: { p: Placement; instructor: boolean }) {
  return (
    <li className="vv-placement">
      <div className="vv-placement__main">
        <Link className="vv-placement__title" href={quizPath(p.id)}>
          {p.title}
        </Link>
        <span className="vv-placement__meta">
          {p.title !== p.quiz.title ? `${p.quiz.title} · ` : ""}
          {p.quiz.questionCount} questions · {formatDue(p.settings.dueAt)} · scores{" "}
          {p.settings.releasePolicy === "auto" ? "released when graded" : "held until released"}
        </span>
      </div>
      <nav className="vv-placement__links" aria-label={`${p.title}: staff pages`}>
        <Link className="vv-button vv-button--primary" href={gradingOverviewPath(p.id)}>
          Grading
        </Link>
        <Link className="vv-button" href={regradeRequestsPath(p.id)}>
          Regrade requests
        </Link>
        <Link className="vv-button" href={statisticsPath(p.id)}>
          Statistics
        </Link>
        {instructor && (
          <Link className="vv-button" href={placementSettingsPath(p.id)}>
            Settings
          </Link>
        )}
      </nav>
    </li>
  );
}

export function StaffPlacements({
  session,
  state,
  reload,
}: {
  session: SessionInfo;
  state: PlacementsState;
  reload: () => void;
}) {
  const instructor = session.role === "instructor";
  return (
    <section className="vv-home__section" aria-labelledby="course-quizzes">
      <h2 id="course-quizzes">
        {instructor ? "Quizzes placed in" : "Grading in"} {session.course.title}
      </h2>
      {instructor && (
        <p className="vv-home__staff-actions">
          <Link className="vv-button" href={authoringPath()}>
            Write and publish the course&apos;s own quizzes
          </Link>
        </p>
      )}
      {state.status === "loading" && <p role="status">Loading the course&apos;s quizzes…</p>}
      {state.status === "failed" && (
        <p className="vv-notice vv-notice--error" role="alert">
          The course&apos;s quizzes could not be listed: {state.message} Reload the page to try again.
        </p>
      )}
      {state.status === "ready" && state.placements.length === 0 && (
        <>
          <p>No quizzes have been placed in this course yet.</p>
          {instructor ? (
            <LmsHowTo role="instructor" />
          ) : (
            <p className="vv-muted">
              When your instructor places a quiz (from the LMS or here), its grading dashboard is linked from this page.
            </p>
          )}
        </>
      )}
      {state.status === "ready" && state.placements.length > 0 && (
        <ul className="vv-placements" aria-label="Placed quizzes">
          {state.placements.map((p) => (
            <Row key={p.id} p={p} instructor={instructor} />
          ))}
        </ul>
      )}
      {instructor && <PlaceQuizForm onPlaced={reload} />}
    </section>
  );
}
