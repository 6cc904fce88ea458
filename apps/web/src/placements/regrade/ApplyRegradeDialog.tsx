// The confirmation before a regrade's scores are written (the browser's <dialog>, as the quiz's SubmitDialog):
// what changes, that a person's scores are kept, and that each change goes into the score history.
import type { Regrade } from "@volumevisual/quiz-schema";
import { useEffect, useId, useRef } from "react";
import { regradeCountsText } from "./regrade-words.ts";

export function ApplyRegradeDialog(props: { regrade: Regrade; onApply: () => void; onClose: () => void }) {
  const ref = useRef<HTMLDialogElement>(null);
  const titleId = useId();

  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);

  return (
    <dialog ref={ref} className="vv-dialog" aria-labelledby={titleId} onClose={props.onClose}>
      <h2 id={titleId}>Apply this regrade?</h2>
      <p>{regradeCountsText(props.regrade)}</p>
      <p>
        The previewed scores replace the current ones; scores a person gave are kept. Every change is written to the
        question&apos;s score history, and changed scores of released attempts are sent to the LMS again.
      </p>
      <div className="vv-dialog__buttons">
        <button type="button" className="vv-button" autoFocus onClick={props.onClose}>
          Keep previewing
        </button>
        <button
          type="button"
          className="vv-button vv-button--primary"
          onClick={() => {
            props.onClose();
            props.onApply();
          }}
        >
          Apply now
        </button>
      </div>
    </dialog>
  );
}
