// The placement's grading queue (GET /api/placements/:id/grading), refreshed every 3 s while anything of it is
// queued or running. `onProgress` hears of every change in what waits, runs, failed or was done after the first
// load, so the page can reload the attempts whose scores the grader has just written.
import type { GradingStatus } from "@volumevisual/quiz-schema";
import { useCallback } from "react";
import { usePolling } from "../../lib/poll/use-polling.ts";
import { useRemote, type Remote } from "../../lib/poll/use-remote.ts";
import { fetchGradingStatus } from "../../quiz/api/quiz-api.ts";

export const GRADING_POLL_MS = 3000;

export type GradingStatusState = Pick<Remote<GradingStatus>, "error" | "reload"> & { status: GradingStatus | null };

const progressKey = (s: GradingStatus) => `${s.queued}/${s.running}/${s.failed}/${s.doneLastHour}`;

export function useGradingStatus(placementId: string, onProgress: () => void): GradingStatusState {
  const fetcher = useCallback((signal: AbortSignal) => fetchGradingStatus(placementId, signal), [placementId]);
  const {
    data: status,
    error,
    reload,
  } = useRemote(fetcher, (next, previous) => {
    if (previous && progressKey(previous) !== progressKey(next)) onProgress();
  });
  usePolling(status !== null && (status.queued > 0 || status.running > 0), GRADING_POLL_MS, reload);
  return { status, error, reload };
}
