// The survey's place on the quiz's pages: on the start page a "before" survey (and a required one replaces the
// Start button, see QuizIntro), on the review page an "after" survey, each with a link to the survey page and
// whether it has been answered.
import type { SurveyView } from "@volumevisual/quiz-schema";
import { Link } from "../router/router.tsx";
import { surveyPath } from "../router/routes.ts";

export function SurveyNotice({
  placementId,
  view,
  where,
}: {
  placementId: string;
  view: SurveyView | null;
  where: "start" | "review";
}) {
  if (!view?.survey) return null;
  // The start page shows an "after" survey too once the student can answer it (they came back after submitting).
  const relevant = view.position === "before" || (view.position === "after" && !view.needsSubmittedAttempt);
  if (!relevant || (where === "review" && view.position !== "after")) return null;
  const href = surveyPath(placementId);
  if (view.responded)
    return (
      <p className="vv-notice vv-notice--info vv-survey-notice" role="status">
        You have answered the survey “{view.survey.title}”.{" "}
        {view.anonymous ? (
          "It was anonymous, so it cannot be changed."
        ) : view.open ? (
          <Link href={href}>See or change your answers</Link>
        ) : (
          <Link href={href}>See your answers</Link>
        )}
      </p>
    );
  if (!view.open)
    return (
      <p className="vv-notice vv-survey-notice" role="status">
        The survey “{view.survey.title}” has closed.
      </p>
    );
  const when = view.position === "before" ? "before you start" : "now that you have submitted";
  return (
    <p className="vv-notice vv-notice--info vv-survey-notice">
      {view.required ? "Please answer" : "You are invited to answer"} the survey “{view.survey.title}” {when}
      {view.required && view.position === "before" ? " (required)" : ""}.{" "}
      <Link href={href} className="vv-button vv-button--primary vv-button--small">
        Answer the survey
      </Link>
    </p>
  );
}
