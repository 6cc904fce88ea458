// How saving goes, in words ("Saved", "Saving…", "Offline — will retry"). Only problems are
// announced to screen readers; "Saving…" and "Saved" alternate with every pause in typing and would be noise.
import { useEffect, useState } from "react";
import { useQuiz } from "../state/quiz-slice.ts";
import { useQuizSession } from "../state/session-context.tsx";

function seconds(until: number): number {
  return Math.max(0, Math.ceil((until - Date.now()) / 1000));
}

export function SaveStatusView() {
  const status = useQuiz((s) => s.save);
  const session = useQuizSession();
  const [, tick] = useState(0);
  const waiting = status.kind === "offline" || status.kind === "retrying";
  useEffect(() => {
    if (!waiting) return;
    const t = setInterval(() => tick((n) => n + 1), 1000);
    return () => clearInterval(t);
  }, [waiting]);

  let text: string;
  let problem = false;
  switch (status.kind) {
    case "saved":
      text = "Saved";
      break;
    case "saving":
      text = "Saving…";
      break;
    case "offline":
      text = "Offline — will retry";
      problem = true;
      break;
    case "retrying":
      text = `The server did not save (${status.message}) — retrying in ${seconds(status.retryAt)} s`;
      problem = true;
      break;
    case "failed":
      text = `Not saved: ${status.message}`;
      problem = true;
      break;
    case "closed":
      text = "Submitted";
      break;
  }
  return (
    <span className="vv-save" data-save-state={status.kind}>
      <span className="vv-save__dot" aria-hidden="true" />
      <span role={problem ? "alert" : undefined}>{text}</span>
      {(status.kind === "offline" || status.kind === "retrying" || status.kind === "failed") && (
        <button type="button" className="vv-button vv-button--small" onClick={() => session.retrySaves()}>
          Retry now
        </button>
      )}
    </span>
  );
}
