// The app shell: the header, and the page for the current address (router/routes.ts). Heavy pages (the study
// component pulls in three.js) load on demand, so the landing page and sign-in stay light.
import { lazy, Suspense, type ReactNode, useEffect } from "react";
import { matchRoute, type RouteMatch, type RouteName } from "./router/routes.ts";
import { useLocation } from "./router/router.tsx";
import { AppHeader } from "./shell/AppHeader.tsx";
import { Home } from "./pages/Home.tsx";
import { NotFound } from "./pages/NotFound.tsx";
import { SignIn } from "./pages/SignIn.tsx";
import "./styles/app.css";
import "./styles/shell.css";

const StudyPage = lazy(() => import("./study/StudyPage.tsx"));
const About = lazy(() => import("./pages/About.tsx"));
const QuizPage = lazy(() => import("./quiz/QuizPage.tsx"));
const SettingsPage = lazy(() => import("./placements/SettingsPage.tsx"));
const RegradeRequestsPage = lazy(() => import("./grading/requests/RegradeRequestsPage.tsx"));
const GradingOverviewPage = lazy(() => import("./grading/overview/GradingOverviewPage.tsx"));
const QuestionGradingPage = lazy(() => import("./grading/question/QuestionGradingPage.tsx"));
const StatisticsPage = lazy(() => import("./analytics/StatisticsPage.tsx"));
const SurveyPage = lazy(() => import("./survey/SurveyPage.tsx"));
const AuthoringListPage = lazy(() => import("./authoring/AuthoringListPage.tsx"));
const QuizEditorPage = lazy(() => import("./authoring/QuizEditorPage.tsx"));
const VersionsPage = lazy(() => import("./authoring/versions/VersionsPage.tsx"));

interface PageDef {
  title: (route: RouteMatch) => string;
  /** The view hints in the header. */
  hints?: boolean;
  render: (route: RouteMatch) => ReactNode;
}

/** One entry per route name: adding a route to routes.ts without a page here does not compile. */
const PAGES: Record<RouteName, PageDef> = {
  home: { title: () => "VolumeVisual", render: () => <Home /> },
  study: {
    title: () => "Study · VolumeVisual",
    hints: true,
    render: (r) => <StudyPage datasetId={r.params["datasetId"] ?? null} />,
  },
  about: { title: () => "About · VolumeVisual", render: () => <About /> },
  "sign-in": { title: () => "Sign in · VolumeVisual", render: () => <SignIn /> },
  quiz: {
    title: () => "Quiz · VolumeVisual",
    hints: true,
    render: (r) => <QuizPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  "placement-settings": {
    title: () => "Quiz settings · VolumeVisual",
    render: (r) => <SettingsPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  "grading-overview": {
    title: () => "Grading overview · VolumeVisual",
    render: (r) => <GradingOverviewPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  "question-grading": {
    title: () => "Grading a question · VolumeVisual",
    render: (r) => (
      <QuestionGradingPage
        key={`${r.params["placementId"]}/${r.params["questionId"]}`}
        placementId={r.params["placementId"] ?? ""}
        questionId={r.params["questionId"] ?? ""}
      />
    ),
  },
  "regrade-requests": {
    title: () => "Regrade requests · VolumeVisual",
    render: (r) => <RegradeRequestsPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  "placement-statistics": {
    title: () => "Statistics · VolumeVisual",
    render: (r) => <StatisticsPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  "placement-survey": {
    title: () => "Survey · VolumeVisual",
    render: (r) => <SurveyPage key={r.params["placementId"]} placementId={r.params["placementId"] ?? ""} />,
  },
  authoring: { title: () => "Your quizzes · VolumeVisual", render: () => <AuthoringListPage /> },
  "authoring-quiz": {
    title: () => "Editing a quiz · VolumeVisual",
    hints: true,
    render: (r) => <QuizEditorPage key={r.params["quizId"]} quizId={r.params["quizId"] ?? ""} />,
  },
  "authoring-versions": {
    title: () => "Quiz versions · VolumeVisual",
    render: (r) => <VersionsPage key={r.params["quizId"]} quizId={r.params["quizId"] ?? ""} />,
  },
  "not-found": { title: () => "Not found · VolumeVisual", render: () => <NotFound /> },
};

export function App() {
  const location = useLocation();
  const route = matchRoute(location.pathname);
  const page = PAGES[route.name];
  const title = page.title(route);
  useEffect(() => {
    document.title = title;
  }, [title]);
  return (
    <>
      <a className="vv-skip-link" href="#main">
        Skip to content
      </a>
      <AppHeader current={route.name} hints={page.hints ?? false} />
      <Suspense
        fallback={
          <p className="vv-page" role="status">
            Loading…
          </p>
        }
      >
        {page.render(route)}
      </Suspense>
    </>
  );
}
