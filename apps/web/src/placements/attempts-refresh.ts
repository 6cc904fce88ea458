// Reloading what the settings page shows of the attempts after a change (every score saved, the grader's progress,
// a release). A refresh that fails must not throw out of the event handler that started it (an uncaught error, and
// the list silently stale): it becomes a notice with a way to try again, and the list keeps what it showed. When
// refreshes overlap, only the newest one's answer is shown, so a slow early reply never overwrites a later one.

/** Shown above the attempts while the last refresh failed; null once one succeeds. */
export interface RefreshNotice {
  message: string;
}

/** The sentence for a failed refresh: what happened and what the list is now. */
export function refreshFailure(err: unknown): string {
  const status = (err as { status?: unknown } | null)?.status;
  if (status === 401) return "Your session has expired; sign in again to see the latest attempts.";
  const why = err instanceof Error && err.message ? err.message : "the server did not answer";
  return `The attempts could not be refreshed (${why}); the list may be out of date.`;
}

/** A refresh that never rejects: `load`'s answer goes to `show`, a failure to `notice`. */
export function attemptsRefresher<T>(
  load: () => Promise<T>,
  show: (data: T) => void,
  notice: (n: RefreshNotice | null) => void,
): () => Promise<void> {
  let newest = 0;
  return async () => {
    const mine = ++newest;
    try {
      const data = await load();
      if (mine !== newest) return;
      show(data);
      notice(null);
    } catch (err) {
      if (mine === newest) notice({ message: refreshFailure(err) });
    }
  };
}
