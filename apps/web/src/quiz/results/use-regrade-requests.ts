// The student's regrade requests on one attempt, loaded once its scores are released and reloaded after they ask
// (grading/requests/requests-api.ts). A failed load is said, with a way to try again; it never hides the results.
import type { RegradeRequest } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useState } from "react";
import { fetchMyRegradeRequests } from "../../grading/requests/requests-api.ts";

export type RequestsState =
  | { status: "idle" }
  | { status: "loading" }
  | { status: "error"; message: string }
  | { status: "ready"; requests: RegradeRequest[] };

export function useRegradeRequests(attemptId: string, released: boolean) {
  // Kept per attempt: another attempt's requests are never shown for this one (a reload keeps the list shown).
  const [loaded, setLoaded] = useState<{ attemptId: string; state: RequestsState }>({
    attemptId: "",
    state: { status: "idle" },
  });
  const [generation, setGeneration] = useState(0);
  useEffect(() => {
    if (!released) return;
    const abort = new AbortController();
    fetchMyRegradeRequests(attemptId, abort.signal).then(
      (list) => setLoaded({ attemptId, state: { status: "ready", requests: list.requests } }),
      (err: unknown) => {
        if (!abort.signal.aborted)
          setLoaded({
            attemptId,
            state: { status: "error", message: err instanceof Error ? err.message : String(err) },
          });
      },
    );
    return () => abort.abort();
  }, [attemptId, released, generation]);
  const reload = useCallback(() => setGeneration((n) => n + 1), []);
  const state: RequestsState = !released
    ? { status: "idle" }
    : loaded.attemptId === attemptId
      ? loaded.state
      : { status: "loading" };
  return { state, reload };
}
