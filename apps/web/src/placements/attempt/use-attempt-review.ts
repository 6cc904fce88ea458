// One attempt as staff review it (GET /api/attempts/:id/review), refreshed every 3 s while the automatic grader
// has a job of it queued or running, so its scores and images appear without a reload; the refreshing stops when
// none is left and when the grader closes.
import type { QuestionScore } from "@volumevisual/quiz-schema";
import { useCallback } from "react";
import { usePolling } from "../../lib/poll/use-polling.ts";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { fetchAttemptReview } from "../../quiz/api/quiz-api.ts";
import { graderBusy } from "./grader-state.ts";

export const GRADER_POLL_MS = 3000;

export function useAttemptReview(attemptId: string) {
  const fetcher = useCallback((signal: AbortSignal) => fetchAttemptReview(attemptId, signal), [attemptId]);
  const { data: review, error, reload, show } = useRemote(fetcher);
  const busy = review?.scores.some(graderBusy) ?? false;
  usePolling(busy, GRADER_POLL_MS, reload);

  /** Shows a score the API has just returned, before the next reload brings the rest of the attempt. */
  const replaceScore = useCallback(
    (score: QuestionScore) => {
      if (review)
        show({ ...review, scores: review.scores.map((s) => (s.questionId === score.questionId ? score : s)) });
    },
    [review, show],
  );

  return { review, error, reload, replaceScore, busy };
}
