// The statistics reply for the view in the address: fetched again when the view changes or on reload, the newer
// request aborting the older, the last reply kept on screen while the next one loads, and the HTTP status kept so
// that the error page can say how to get in (StaffPageError).
import type { PlacementStatistics } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useState } from "react";
import { fetchStatistics } from "./statistics-api.ts";
import type { StatisticsView } from "./statistics-view.ts";

export interface StatisticsState {
  data: PlacementStatistics | null;
  loading: boolean;
  /** Whole seconds the request in flight has taken so far, for the progress text. */
  elapsed: number;
  error: { message: string; httpStatus: number | null } | null;
  reload: () => void;
}

interface Result {
  /** The request this answers: placement, view and reload count. */
  key: string;
  data: PlacementStatistics | null;
  error: StatisticsState["error"];
}

export function useStatistics(placementId: string, view: StatisticsView): StatisticsState {
  const [tick, setTick] = useState(0);
  const [result, setResult] = useState<Result>({ key: "", data: null, error: null });
  const [seconds, setSeconds] = useState({ key: "", n: 0 });
  const { attempts, group } = view;
  const key = JSON.stringify([placementId, attempts, group, tick]);
  const loading = result.key !== key;

  useEffect(() => {
    const abort = new AbortController();
    fetchStatistics(placementId, { attempts, group }, abort.signal).then(
      (data) => {
        if (!abort.signal.aborted) setResult({ key, data, error: null });
      },
      (err: unknown) => {
        if (abort.signal.aborted) return;
        const error = {
          message: err instanceof Error ? err.message : String(err),
          httpStatus: (err as { status?: number }).status ?? null,
        };
        setResult((prev) => ({ key, data: prev.data, error }));
      },
    );
    return () => abort.abort();
  }, [placementId, attempts, group, key]);

  useEffect(() => {
    if (!loading) return;
    const timer = window.setInterval(
      () => setSeconds((prev) => (prev.key === key ? { key, n: prev.n + 1 } : { key, n: 1 })),
      1000,
    );
    return () => window.clearInterval(timer);
  }, [loading, key]);

  const reload = useCallback(() => setTick((t) => t + 1), []);
  return {
    data: result.data,
    loading,
    elapsed: loading && seconds.key === key ? seconds.n : 0,
    error: result.error,
    reload,
  };
}
