// Before an attempt: what the quiz is, how long it takes, when it is due (with the time zone), the attempts left,
// when scores and the correct answers are shown, and the Start button. Staff who open the student's page are sent
// to the settings page instead.
import type { Placement } from "@volumevisual/quiz-schema";
import { Link } from "../../router/router.tsx";
import { QuizText } from "../text/QuizText.tsx";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";
import { QuizNotices } from "../player/QuizNotices.tsx";
import { formatInstant, formatMinutes, revealAnswersText } from "./format-settings.ts";
import { SurveyNotice } from "../../survey/SurveyNotice.tsx";
import { surveyStartBlocker, useSurveyView } from "../../survey/use-survey-view.ts";

export function QuizFacts({ placement }: { placement: Placement }) {
  const s = placement.settings;
  const extra = placement.me?.extraTimeMinutes ?? 0;
  return (
    <dl className="vv-facts">
      <dt>Questions</dt>
      <dd>
        {placement.quiz.questionCount} ({placement.quiz.maxScore} points)
      </dd>
      <dt>Time limit</dt>
      <dd>
        {s.timeLimitMinutes === null ? "None" : formatMinutes(s.timeLimitMinutes)}
        {s.timeLimitMinutes !== null && extra > 0 && <> plus {formatMinutes(extra)} extra time for you</>}
        {s.timeLimitMinutes !== null && ", counted from when you start; the attempt is submitted when it runs out"}
      </dd>
      <dt>Due</dt>
      <dd>{s.dueAt === null ? "No due date" : formatInstant(s.dueAt)}</dd>
      <dt>Attempts</dt>
      <dd>
        {s.attemptsAllowed === null ? "Unlimited" : s.attemptsAllowed + (placement.me?.extraAttempts ?? 0)}
        {placement.me && placement.me.attemptsLeft !== null && <> ({placement.me.attemptsLeft} left)</>}
      </dd>
      <dt>Scores</dt>
      <dd>
        {s.releasePolicy === "auto"
          ? "Shown to you as soon as every answer of your attempt is graded"
          : "Shown to you when your instructor releases them"}
      </dd>
      <dt>Correct answers</dt>
      <dd>{revealAnswersText(s)}</dd>
    </dl>
  );
}

export function startBlocker(placement: Placement): string | null {
  if (placement.settings.dueAt && Date.parse(placement.settings.dueAt) <= Date.now())
    return "This quiz was due; no new attempt can be started.";
  if (placement.me?.attemptsLeft === 0) return "You have used all your attempts.";
  return null;
}

export function QuizIntro() {
  const placement = useQuiz((s) => s.placement);
  const starting = useQuiz((s) => s.starting);
  const session = useQuizSession();
  // Students only: staff have no survey to answer here.
  const survey = useSurveyView(placement && placement.me !== undefined ? placement.id : null).state;
  if (!placement) return null;
  const staff = placement.me === undefined;
  const surveyView = survey.status === "ready" ? survey.view : null;
  const blocker = startBlocker(placement);
  // A required survey before the quiz: its notice (with the link) stands where the Start button would. The button
  // waits for the survey's view, so it never offers a start the server would refuse.
  const surveyFirst = surveyStartBlocker(surveyView);
  return (
    <main id="main" className="vv-page vv-quiz-page vv-quiz-intro">
      <h1>{placement.title}</h1>
      <QuizNotices />
      {placement.quiz.description && <QuizText source={placement.quiz.description} className="vv-prose" />}
      <QuizFacts placement={placement} />
      {staff ? (
        <p>
          You are signed in as course staff; students take the quiz on this page.{" "}
          <Link href={`/placements/${encodeURIComponent(placement.id)}/settings`}>
            Open the quiz settings and attempts
          </Link>
          .
        </p>
      ) : (
        <>
          <p>
            Every change you make is saved as you go. You can leave and come back on any device until you submit
            {placement.settings.timeLimitMinutes !== null && " (the clock keeps running while you are away)"}.
          </p>
          <SurveyNotice placementId={placement.id} view={surveyView} where="start" />
          {blocker ? (
            <p role="status">{blocker}</p>
          ) : surveyFirst || survey.status === "loading" ? null : (
            <p>
              <button
                type="button"
                className="vv-button vv-button--primary"
                disabled={starting}
                onClick={() => void session.start()}
              >
                {starting ? "Starting…" : "Start the quiz"}
              </button>
            </p>
          )}
        </>
      )}
    </main>
  );
}
