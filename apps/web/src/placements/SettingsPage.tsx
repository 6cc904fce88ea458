// The instructor's page for one quiz placement, /placements/<placementId>/settings, where an LTI launch sends
// instructors and TAs: the attempts allowed, time limit, due date (each the quiz's own value, none, or a value of
// this placement's) and release policy; extra time and attempts for individual students (applied to attempts
// already running); the automatic grader's queue; the students' attempts with the grader's results, scoring by
// hand and release; and regrades.
import { useMemo } from "react";
import { Link } from "../router/router.tsx";
import { gradingOverviewPath, quizPath, statisticsPath } from "../router/routes.ts";
import { AccommodationsSection } from "./AccommodationsSection.tsx";
import { AttemptsSection } from "./AttemptsSection.tsx";
import { AutomaticGradingSection } from "./grading/AutomaticGradingSection.tsx";
import { useGradingStatus } from "./grading/use-grading-status.ts";
import { questionTitles } from "./question-titles.ts";
import { RegradeSection } from "./regrade/RegradeSection.tsx";
import { SettingsForm } from "./SettingsForm.tsx";
import { usePlacementAdmin } from "./use-placement-admin.ts";
import "../quiz/quiz.css";
import "./placements.css";
import { StaffPageError } from "./StaffPageError.tsx";
import { SurveySettingsSection } from "../survey/SurveySettingsSection.tsx";

export default function SettingsPage({ placementId }: { placementId: string }) {
  const { state, update, reloadAttempts, refreshNotice } = usePlacementAdmin(placementId);
  // The grader's progress shows in the attempts list (totals, failures), so each change reloads the attempts.
  const grading = useGradingStatus(placementId, () => void reloadAttempts());
  const quiz = state.status === "ready" ? state.data.quiz : null;
  const titleOf = useMemo(() => questionTitles(quiz ?? { questions: [] }), [quiz]);
  if (state.status === "loading")
    return (
      <main id="main" className="vv-page vv-admin">
        <p role="status">Loading the quiz settings…</p>
      </main>
    );
  if (state.status === "error")
    return (
      <StaffPageError
        title="The quiz settings could not be opened"
        message={state.message}
        httpStatus={state.httpStatus}
      />
    );
  const { data } = state;
  const instructor = data.session.role === "instructor";
  return (
    <main id="main" className="vv-page vv-admin">
      <h1>Quiz settings: {data.placement.title}</h1>
      <p className="vv-admin__lead">
        {data.quiz.title}: {data.placement.quiz.questionCount} questions, {data.placement.quiz.maxScore} points.{" "}
        <Link href={quizPath(placementId)}>The student&apos;s page</Link> ·{" "}
        <Link href={gradingOverviewPath(placementId)}>Grading overview</Link> ·{" "}
        <Link href={statisticsPath(placementId)}>Statistics</Link>
        {!instructor && " · You are signed in as a teaching assistant: you can grade and release, not change settings."}
      </p>
      <SettingsForm
        placement={data.placement}
        quizSettings={data.quiz.settings}
        canEdit={instructor}
        onSaved={(placement) => {
          update({ placement });
          void reloadAttempts();
        }}
      />
      <SurveySettingsSection placementId={placementId} canEdit={instructor} />
      <AccommodationsSection
        placementId={placementId}
        attempts={data.attempts}
        accommodations={data.accommodations}
        canEdit={instructor}
        onChanged={() => void reloadAttempts()}
      />
      <AutomaticGradingSection placementId={placementId} grading={grading} titleOf={titleOf} />
      {refreshNotice && (
        <p className="vv-notice vv-notice--error" role="alert">
          {refreshNotice.message}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void reloadAttempts()}>
            Try again
          </button>
        </p>
      )}
      <AttemptsSection
        placementId={placementId}
        quiz={data.quiz}
        attempts={data.attempts}
        onChanged={() => {
          void reloadAttempts();
          void grading.reload();
        }}
      />
      <RegradeSection
        placementId={placementId}
        quiz={data.quiz}
        canEdit={instructor}
        titleOf={titleOf}
        onApplied={() => void reloadAttempts()}
      />
    </main>
  );
}
