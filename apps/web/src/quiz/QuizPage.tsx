// The quiz player at /quiz/<placementId> (paper section 4.3, Figure 5), where an LTI launch sends
// a student. One study store (the study component's viewer and dataset slices, plus the quiz attempt's slice),
// one render stage and one QuizSession per page; the current question is kept in the address (?q=) so that a
// reload comes back to it. What shows depends on the session's phase: the start page, the attempt, or a
// submitted attempt with its scores once released.
import { useEffect, useState } from "react";
import { navigate, useLocation } from "../router/router.tsx";
import { httpDatasetDeps } from "../study/data/dataset-deps.ts";
import { createStage } from "../study/layout/stage.ts";
import { StageProvider } from "../study/layout/stage-context.tsx";
import { StudyStoreProvider } from "../study/store/context.tsx";
import { createStudyStore } from "../study/store/study-store.ts";
import { httpQuizServices } from "./api/http-services.ts";
import { QuizIntro } from "./intro/QuizIntro.tsx";
import { QuizPlayer } from "./player/QuizPlayer.tsx";
import { AttemptReview } from "./results/AttemptReview.tsx";
import { QuizSession } from "./state/quiz-session.ts";
import { createQuizSlice, useQuiz, type QuizSlice } from "./state/quiz-slice.ts";
import { QuizSessionProvider } from "./state/session-context.tsx";
import "../study/study.css";
import "../study/controls/controls.css";
import "./quiz.css";

function makeQuiz() {
  const deps = httpDatasetDeps();
  // No pipeline strips during a quiz (paper P1, simplicity); the folds open as in the study component.
  const store = createStudyStore<QuizSlice>({ deps, extra: createQuizSlice, preferences: { showPipeline: false } });
  const stage = createStage(store, (status) => store.getState().setRendererStatus(status));
  return { store, stage, deps, session: new QuizSession(store, httpQuizServices) };
}

function QuizPhase({ placementId }: { placementId: string }) {
  const phase = useQuiz((s) => s.phase);
  const error = useQuiz((s) => s.error);
  const currentId = useQuiz((s) => s.currentId);
  const location = useLocation();

  // The question on screen is in the address, so a reload (or a shared link) comes back to it.
  useEffect(() => {
    if (phase !== "taking" || !currentId) return;
    const params = new URLSearchParams(location.search);
    if (params.get("q") === currentId) return;
    params.set("q", currentId);
    navigate(`${location.pathname}?${params.toString()}`, { replace: true, keepScroll: true });
  }, [phase, currentId, location.pathname, location.search]);

  switch (phase) {
    case "loading":
      return (
        <main id="main" className="vv-page vv-quiz-page">
          <p role="status">Loading the quiz…</p>
        </main>
      );
    case "error":
      return <QuizError placementId={placementId} message={error ?? "Something went wrong."} />;
    case "intro":
      return <QuizIntro />;
    case "taking":
      return <QuizPlayer />;
    case "submitted":
      return <AttemptReview />;
  }
}

function QuizError({ placementId, message }: { placementId: string; message: string }) {
  const signedOut = /sign in/i.test(message);
  return (
    <main id="main" className="vv-page vv-quiz-page">
      <h1>The quiz could not be opened</h1>
      <p role="alert">{message}</p>
      {signedOut ? (
        <p>
          Open the quiz from your course in the LMS, or <a href="/sign-in">sign in</a> and come back to{" "}
          <a href={`/quiz/${encodeURIComponent(placementId)}`}>this page</a>.
        </p>
      ) : (
        <p>
          <button type="button" className="vv-button" onClick={() => window.location.reload()}>
            Try again
          </button>
        </p>
      )}
    </main>
  );
}

export default function QuizPage({ placementId }: { placementId: string }) {
  const [quiz] = useState(makeQuiz);
  const { store, stage, session } = quiz;

  useEffect(() => {
    void session.open(placementId, new URLSearchParams(window.location.search).get("q"));
    return () => session.close();
  }, [session, placementId]);

  useEffect(() => () => quiz.deps.dispose(), [quiz]);

  return (
    <StudyStoreProvider store={store}>
      <StageProvider stage={stage}>
        <QuizSessionProvider session={session}>
          <QuizPhase placementId={placementId} />
        </QuizSessionProvider>
      </StageProvider>
    </StudyStoreProvider>
  );
}
