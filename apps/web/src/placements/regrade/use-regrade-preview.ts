// One regrade with its preview (GET /api/placements/:id/regrades/:regradeId), refreshed every 3 s while the grader
// prepares it; `onState` hears of each new state (so the list of regrades can be reloaded).
import type { Regrade } from "@volumevisual/quiz-schema";
import { useCallback } from "react";
import { usePolling } from "../../lib/poll/use-polling.ts";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { fetchRegrade } from "../../quiz/api/quiz-api.ts";

export const REGRADE_POLL_MS = 3000;

export function useRegradePreview(placementId: string, regradeId: string, onState: (r: Regrade) => void) {
  const fetcher = useCallback(
    (signal: AbortSignal) => fetchRegrade(placementId, regradeId, signal),
    [placementId, regradeId],
  );
  const {
    data: regrade,
    error,
    reload,
    show,
  } = useRemote(fetcher, (next, previous) => {
    if (previous && previous.state !== next.state) onState(next);
  });
  usePolling(regrade?.state === "preparing", REGRADE_POLL_MS, reload);
  return { regrade, error, reload, show };
}
