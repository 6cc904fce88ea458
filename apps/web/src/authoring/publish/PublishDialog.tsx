// Publishing: a note for the version list, then POST publish after every edit is saved. The server answers with
// the new version, or refuses: 422 with the issues that keep the draft from being a quiz, or 409 `rubric_unfair`
// with the parameter tasks whose "Test this question" is missing, failed or out of date (PublishBlockers). Those
// are listed, and "Publish anyway" needs a second, explicit confirmation before it sends acceptUntestedOrUnfair.
import type { DraftIssue, PublishBlockers, PublishedVersion } from "@volumevisual/quiz-schema";
import { useEffect, useId, useRef, useState } from "react";
import { Link } from "../../router/router.tsx";
import { authoringVersionsPath } from "../../router/routes.ts";
import { publishBlockers, publishIssues, publishQuiz } from "../authoring-api.ts";

const REASON: Record<PublishBlockers["questions"][number]["reason"], string> = {
  untested: "never tested",
  unfair: "its rubric was found unfair",
  stale: "edited since its last test",
};

type Phase =
  | { kind: "form" }
  | { kind: "sending" }
  | { kind: "blocked"; blockers: PublishBlockers; confirming: boolean }
  | { kind: "issues"; issues: DraftIssue[] }
  | { kind: "error"; message: string }
  | { kind: "done"; version: PublishedVersion };

export function PublishDialog(props: {
  quizId: string;
  /** Saves what is unsaved; rejects or resolves false when the draft could not be saved. */
  saveFirst: () => Promise<boolean>;
  titleOf: (questionId: string) => string;
  onPublished: (version: PublishedVersion) => void;
  onClose: () => void;
}) {
  const ref = useRef<HTMLDialogElement>(null);
  const titleId = useId();
  const noteId = useId();
  const [note, setNote] = useState("");
  const [phase, setPhase] = useState<Phase>({ kind: "form" });

  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);

  const send = async (acceptUntestedOrUnfair: boolean) => {
    setPhase({ kind: "sending" });
    if (!(await props.saveFirst())) {
      setPhase({ kind: "error", message: "The draft could not be saved; publish once it is (see the save status)." });
      return;
    }
    try {
      const version = await publishQuiz(props.quizId, { note, acceptUntestedOrUnfair });
      setPhase({ kind: "done", version });
      props.onPublished(version);
    } catch (err) {
      const blockers = publishBlockers(err);
      const issues = publishIssues(err);
      if (blockers) setPhase({ kind: "blocked", blockers, confirming: false });
      else if (issues) setPhase({ kind: "issues", issues });
      else setPhase({ kind: "error", message: err instanceof Error ? err.message : String(err) });
    }
  };

  return (
    <dialog ref={ref} className="vv-dialog vv-author-publish" aria-labelledby={titleId} onClose={props.onClose}>
      <h2 id={titleId}>{phase.kind === "done" ? `Published version ${phase.version.number}` : "Publish the quiz"}</h2>
      {phase.kind === "done" ? (
        <>
          <p role="status">
            Version {phase.version.number} is published: new attempts get it; attempts already running keep the version
            they started with.
          </p>
          <p>
            <Link href={authoringVersionsPath(props.quizId)}>See the versions and what changed</Link>
          </p>
          <div className="vv-dialog__buttons">
            <button type="button" className="vv-button vv-button--primary" autoFocus onClick={props.onClose}>
              Done
            </button>
          </div>
        </>
      ) : (
        <>
          <p>
            Publishing makes the draft a new version that cannot change. New attempts get it; running attempts keep
            theirs.
          </p>
          <label htmlFor={noteId}>Note for the version list (optional)</label>
          <textarea
            id={noteId}
            rows={2}
            maxLength={1000}
            value={note}
            disabled={phase.kind === "sending"}
            onChange={(e) => setNote(e.target.value)}
          />
          {phase.kind === "sending" && <p role="status">Publishing…</p>}
          {phase.kind === "error" && (
            <p className="vv-notice vv-notice--error" role="alert">
              Not published: {phase.message}
            </p>
          )}
          {phase.kind === "issues" && (
            <div className="vv-notice vv-notice--error" role="alert">
              <p>Not published: the draft has issues to fix first (listed beside the editor).</p>
              <ul>
                {phase.issues.slice(0, 10).map((i, n) => (
                  <li key={n}>
                    {i.path.join(" › ")}: {i.message}
                  </li>
                ))}
              </ul>
            </div>
          )}
          {phase.kind === "blocked" && (
            <div className="vv-notice vv-notice--error" role="alert">
              <p>Not published: these parameter tasks have no passing “Test this question”.</p>
              <ul aria-label="Questions that keep the quiz from being published">
                {phase.blockers.questions.map((b) => (
                  <li key={b.questionId}>
                    <strong>{props.titleOf(b.questionId)}</strong> ({REASON[b.reason]}): {b.message}
                  </li>
                ))}
              </ul>
              {phase.confirming ? (
                <>
                  <p>Students may then be graded by a rubric that has not been shown to be fair. Publish anyway?</p>
                  <div className="vv-dialog__buttons">
                    <button
                      type="button"
                      className="vv-button"
                      onClick={() => setPhase({ ...phase, confirming: false })}
                    >
                      No, go back
                    </button>
                    <button type="button" className="vv-button vv-button--primary" onClick={() => void send(true)}>
                      Yes, publish anyway
                    </button>
                  </div>
                </>
              ) : (
                <button
                  type="button"
                  className="vv-button vv-button--small"
                  onClick={() => setPhase({ ...phase, confirming: true })}
                >
                  Publish anyway…
                </button>
              )}
            </div>
          )}
          <div className="vv-dialog__buttons">
            <button type="button" className="vv-button" onClick={props.onClose}>
              Cancel
            </button>
            <button
              type="button"
              className="vv-button vv-button--primary"
              disabled={phase.kind === "sending"}
              onClick={() => void send(false)}
            >
              Publish
            </button>
          </div>
        </>
      )}
    </dialog>
  );
}
