// The app's client-side routes: one table of path patterns, matched by a pure function so that the
// shell, links and tests agree. Another page is one line here and one in App.tsx's page map (TypeScript insists).
// Server-side paths (/api/*, /lti/*, /datasets/*) never reach the client router (apps/api routes/static.ts).

export const ROUTES = [
  { name: "home", path: "/" },
  { name: "study", path: "/study" },
  { name: "study", path: "/study/:datasetId" },
  { name: "about", path: "/about" },
  { name: "sign-in", path: "/sign-in" },
  { name: "quiz", path: "/quiz/:placementId" },
  { name: "placement-settings", path: "/placements/:placementId/settings" },
  { name: "regrade-requests", path: "/placements/:placementId/regrade-requests" },
  { name: "grading-overview", path: "/placements/:placementId/grading" },
  { name: "question-grading", path: "/placements/:placementId/grading/:questionId" },
  { name: "placement-statistics", path: "/placements/:placementId/statistics" },
  { name: "placement-survey", path: "/placements/:placementId/survey" },
  { name: "authoring", path: "/authoring" },
  { name: "authoring-quiz", path: "/authoring/quizzes/:quizId" },
  { name: "authoring-versions", path: "/authoring/quizzes/:quizId/versions" },
] as const;

export type RouteName = (typeof ROUTES)[number]["name"] | "not-found";

export interface RouteMatch {
  name: RouteName;
  /** Decoded values of the pattern's `:name` segments. */
  params: Readonly<Record<string, string>>;
}

/** `pattern`'s params when `pathname` matches it (a trailing slash is allowed), else null. */
export function matchPath(pattern: string, pathname: string): Record<string, string> | null {
  const want = pattern.split("/").filter(Boolean);
  const have = pathname.split("/").filter(Boolean);
  if (want.length !== have.length) return null;
  const params: Record<string, string> = {};
  for (let i = 0; i < want.length; i++) {
    const w = want[i]!;
    const h = have[i]!;
    if (w.startsWith(":")) {
      let value: string;
      try {
        value = decodeURIComponent(h);
      } catch {
        return null;
      }
      if (value === "") return null;
      params[w.slice(1)] = value;
    } else if (w !== h) return null;
  }
  return params;
}

export function matchRoute(pathname: string): RouteMatch {
  for (const route of ROUTES) {
    const params = matchPath(route.path, pathname);
    if (params) return { name: route.name, params };
  }
  return { name: "not-found", params: {} };
}

/** The study component's address for a data set, with an optional query (the view state, see study/url-state). */
export function studyPath(datasetId?: string | null, query = ""): string {
  // ":" is kept as it is (legal in a path): local volumes' ids ("local:<sha>", study/local/) read as typed.
  const base = datasetId ? `/study/${encodeURIComponent(datasetId).replace(/%3A/g, ":")}` : "/study";
  return query ? `${base}?${query.replace(/^\?/, "")}` : base;
}

export const quizPath = (placementId: string) => `/quiz/${encodeURIComponent(placementId)}`;

/** A placement's settings, for instructors (apps/web/src/placements/SettingsPage.tsx). */
export const placementSettingsPath = (placementId: string) => `/placements/${encodeURIComponent(placementId)}/settings`;

/** The grading overview of a placement (apps/web/src/grading/overview/). */
export const gradingOverviewPath = (placementId: string) => `/placements/${encodeURIComponent(placementId)}/grading`;

/** A placement's statistics, for staff (apps/web/src/analytics/), with a view's query (analytics/statistics-view.ts). */
export const statisticsPath = (placementId: string, query = "") =>
  `/placements/${encodeURIComponent(placementId)}/statistics${query ? `?${query.replace(/^\?/, "")}` : ""}`;

/** Students' regrade requests of a placement, for staff (apps/web/src/grading/requests/). */
export const regradeRequestsPath = (placementId: string) =>
  `/placements/${encodeURIComponent(placementId)}/regrade-requests`;

/** A placement's survey, where a student answers it (apps/web/src/survey/). */
export const surveyPath = (placementId: string) => `/placements/${encodeURIComponent(placementId)}/survey`;

/** The course's quizzes, for instructors (apps/web/src/authoring/). */
export const authoringPath = () => "/authoring";

/** The editor of one course quiz; `questionId` opens that question. */
export const authoringQuizPath = (quizId: string, questionId?: string) =>
  `/authoring/quizzes/${encodeURIComponent(quizId)}${questionId ? `?question=${encodeURIComponent(questionId)}` : ""}`;

/** A course quiz's published versions and the difference between two (`from`, `to`: version numbers). */
export const authoringVersionsPath = (quizId: string, from?: number, to?: number) =>
  `/authoring/quizzes/${encodeURIComponent(quizId)}/versions${from !== undefined && to !== undefined ? `?from=${from}&to=${to}` : ""}`;
