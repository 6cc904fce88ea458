// When a running attempt asks the server again (QuizSession.refresh): every POLL_MS, and whenever the page comes
// back (visible again, focused, online), so a changed deadline, answers saved on another device and a closure
// elsewhere show up; and when the page goes away (hidden, pagehide), unsaved answers are sent at once, in requests
// that outlive the page.

/** How often a running attempt asks the server what changed (deadline, answers from elsewhere, closure). */
export const POLL_MS = 10_000;

export interface QuizEnvironment {
  /** Where pagehide, online and focus arrive (window). */
  window: Pick<Window, "addEventListener" | "removeEventListener">;
  /** Where visibilitychange arrives (document). */
  document: Pick<Document, "addEventListener" | "removeEventListener" | "visibilityState">;
}

export interface AttemptWatchActions {
  /** Ask the server what changed. */
  refresh(): void;
  /** Send every unsaved answer now, with keepalive. */
  flush(): void;
  /** Retry failed saves now (the network is back). */
  retry(): void;
}

/** Starts watching; the function returned stops it (listeners and the poll). */
export function watchAttempt(env: QuizEnvironment, actions: AttemptWatchActions): () => void {
  const listeners: [target: "window" | "document", type: string, fn: () => void][] = [];
  const on = (target: "window" | "document", type: string, fn: () => void) => {
    env[target].addEventListener(type, fn);
    listeners.push([target, type, fn]);
  };
  // Leaving the page (closing the tab, navigating away, the phone locking): send everything now.
  on("document", "visibilitychange", () => {
    if (env.document.visibilityState === "hidden") actions.flush();
    else actions.refresh();
  });
  on("window", "pagehide", () => actions.flush());
  on("window", "online", () => {
    actions.retry();
    actions.refresh();
  });
  on("window", "focus", () => actions.refresh());
  const poll = setInterval(() => actions.refresh(), POLL_MS);
  return () => {
    for (const [target, type, fn] of listeners.splice(0)) env[target].removeEventListener(type, fn);
    clearInterval(poll);
  };
}
