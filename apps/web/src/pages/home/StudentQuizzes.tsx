// A student's home: the course's quizzes with where they stand on each (placement-status.ts) and the way in.
import type { Placement, SessionInfo } from "@volumevisual/quiz-schema";
import { Link } from "../../router/router.tsx";
import { quizPath } from "../../router/routes.ts";
import { formatDue } from "./format-due.ts";
import { LmsHowTo } from "./LmsHowTo.tsx";
import { studentStatus } from "./placement-status.ts";
import type { PlacementsState } from "./use-placements.ts";

function Row({ p, now }: { p: Placement; now: Date }) {
  const status = studentStatus(p, now);
  const left = p.me?.attemptsLeft;
  return (
    <li className="vv-placement" data-open={status.open}>
      <div className="vv-placement__main">
        <Link className="vv-placement__title" href={quizPath(p.id)}>
          {p.title}
        </Link>
        <span className="vv-placement__meta">
          {p.quiz.questionCount} questions · {formatDue(p.settings.dueAt)}
          {left !== undefined && left !== null ? ` · ${left} ${left === 1 ? "attempt" : "attempts"} left` : ""}
        </span>
      </div>
      <span className="vv-placement__status">{status.text}</span>
      <Link
        className={`vv-button${status.open ? " vv-button--primary" : ""}`}
        href={quizPath(p.id)}
        aria-label={`${status.action}: ${p.title}`}
      >
        {status.action}
      </Link>
    </li>
  );
}

export function StudentQuizzes({ session, state }: { session: SessionInfo; state: PlacementsState }) {
  const now = new Date();
  return (
    <section className="vv-home__section" aria-labelledby="your-quizzes">
      <h2 id="your-quizzes">Your quizzes in {session.course.title}</h2>
      {state.status === "loading" && <p role="status">Loading your course&apos;s quizzes…</p>}
      {state.status === "failed" && (
        <p className="vv-notice vv-notice--error" role="alert">
          Your quizzes could not be listed: {state.message} Reload the page to try again.
        </p>
      )}
      {state.status === "ready" && state.placements.length === 0 && (
        <>
          <p>No quizzes have been placed in this course yet.</p>
          <LmsHowTo role="student" />
        </>
      )}
      {state.status === "ready" && state.placements.length > 0 && (
        <ul className="vv-placements" aria-label="Quizzes">
          {state.placements.map((p) => (
            <Row key={p.id} p={p} now={now} />
          ))}
        </ul>
      )}
    </section>
  );
}
