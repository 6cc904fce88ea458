// The signed-in caller's view of a placement's survey (GET /api/placements/:id/survey), loaded once per placement,
// for the quiz's start page, the review page and the survey page itself.
import type { SurveyView } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useState } from "react";
import { HttpError } from "../lib/http/http-error.ts";
import { fetchSurveyView } from "./survey-api.ts";

export type SurveyViewState =
  | { status: "loading" }
  | { status: "error"; message: string; httpStatus: number | null }
  | { status: "ready"; view: SurveyView };

async function loadView(placementId: string, signal?: AbortSignal): Promise<SurveyViewState> {
  try {
    return { status: "ready", view: await fetchSurveyView(placementId, signal) };
  } catch (err) {
    return {
      status: "error",
      message: err instanceof Error ? err.message : String(err),
      httpStatus: err instanceof HttpError ? err.status : null,
    };
  }
}

/** `placementId` null: nothing is loaded (the caller has no placement yet, or need not know). */
export function useSurveyView(placementId: string | null) {
  const [state, setState] = useState<SurveyViewState>({ status: "loading" });
  useEffect(() => {
    if (placementId === null) return;
    const abort = new AbortController();
    void loadView(placementId, abort.signal).then((next) => {
      if (!abort.signal.aborted) setState(next);
    });
    return () => abort.abort();
  }, [placementId]);
  const setView = useCallback((view: SurveyView) => setState({ status: "ready", view }), []);
  return { state, setView };
}

/** Why the quiz cannot start yet because of its survey, or null: a required "before" survey not yet answered. */
export function surveyStartBlocker(view: SurveyView | null): string | null {
  if (!view?.survey || view.position !== "before" || !view.required || view.responded || !view.open) return null;
  return "Answer the survey of this quiz first: it is required before you start.";
}
