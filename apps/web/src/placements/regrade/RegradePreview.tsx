// One regrade's preview: what each answer had and would get (old → new), which keep a person's score, which the
// grader is still at or failed; the counts; Apply (instructors, once ready, after a confirmation) and Cancel.
import type { Regrade } from "@volumevisual/quiz-schema";
import { useState } from "react";
import { applyRegrade, cancelRegrade } from "../../quiz/api/quiz-api.ts";
import { ApplyRegradeDialog } from "./ApplyRegradeDialog.tsx";
import {
  canApply,
  canCancel,
  itemChangeText,
  itemNote,
  regradeCountsText,
  regradeStateWords,
} from "./regrade-words.ts";
import { useRegradePreview } from "./use-regrade-preview.ts";

function PreviewTable({ regrade, titleOf }: { regrade: Regrade; titleOf: (id: string) => string }) {
  const [onlyChanges, setOnlyChanges] = useState(false);
  const items = onlyChanges ? regrade.items.filter((i) => i.changes || i.state !== "ready") : regrade.items;
  return (
    <>
      <label className="vv-admin__choice">
        <input type="checkbox" checked={onlyChanges} onChange={(e) => setOnlyChanges(e.target.checked)} />
        Only answers whose score changes
      </label>
      <div className="vv-admin__scroll">
        <table className="vv-admin__table">
          <caption className="vv-visually-hidden">The regrade&apos;s answers</caption>
          <thead>
            <tr>
              <th scope="col">Student</th>
              <th scope="col">Attempt</th>
              <th scope="col">Question</th>
              <th scope="col">Old → new</th>
              <th scope="col">Note</th>
            </tr>
          </thead>
          <tbody>
            {items.map((i) => (
              <tr
                key={`${i.attemptId}/${i.questionId}`}
                data-attempt={i.attemptId}
                data-question={i.questionId}
                data-changes={i.changes}
              >
                <th scope="row">{i.student.displayName}</th>
                <td>{i.attemptNumber}</td>
                <td>{titleOf(i.questionId)}</td>
                <td>{itemChangeText(i)}</td>
                <td>{itemNote(i)}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </>
  );
}

export function RegradePreview(props: {
  placementId: string;
  regradeId: string;
  canEdit: boolean;
  titleOf: (id: string) => string;
  onChanged: (r: Regrade) => void;
  onClose: () => void;
}) {
  const { regrade, error, show } = useRegradePreview(props.placementId, props.regradeId, props.onChanged);
  const [confirming, setConfirming] = useState(false);
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);

  async function act(work: () => Promise<Regrade>, done: (r: Regrade) => string) {
    setBusy(true);
    setResult(null);
    try {
      const next = await work();
      show(next);
      setResult({ ok: true, text: done(next) });
    } catch (err) {
      setResult({ ok: false, text: err instanceof Error ? err.message : String(err) });
    } finally {
      setBusy(false);
    }
  }

  const what = regrade ? (regrade.questionId ? props.titleOf(regrade.questionId) : "every question") : "";
  return (
    <div className="vv-regrade__preview" aria-labelledby="regrade-preview-heading" role="group">
      <header className="vv-admin__grader-head">
        <h3 id="regrade-preview-heading">Regrade of {what || "…"}</h3>
        <button type="button" className="vv-button vv-button--small" onClick={props.onClose}>
          Close
        </button>
      </header>
      {error && <p role="alert">The regrade could not be loaded: {error}</p>}
      {!regrade && !error && <p role="status">Loading the regrade…</p>}
      {regrade && (
        <>
          <p>
            <strong>{regradeStateWords(regrade.state)}</strong>
            {regrade.reason && <> · Reason: {regrade.reason}</>}
          </p>
          <p role="status" data-regrade-counts="">
            {regradeCountsText(regrade)}
          </p>
          {(canApply(regrade) || canCancel(regrade) || result) && (
            <p>
              <button
                type="button"
                className="vv-button vv-button--primary"
                disabled={!props.canEdit || busy || !canApply(regrade)}
                onClick={() => setConfirming(true)}
              >
                Apply regrade…
              </button>{" "}
              <button
                type="button"
                className="vv-button"
                disabled={!props.canEdit || busy || !canCancel(regrade)}
                onClick={() =>
                  void act(
                    () => cancelRegrade(props.placementId, regrade.id),
                    () => "The regrade is cancelled; no score changed.",
                  )
                }
              >
                Cancel regrade
              </button>{" "}
              <span className={result && !result.ok ? "vv-admin__error" : ""} role="status">
                {result?.text}
              </span>
            </p>
          )}
          {!props.canEdit && canCancel(regrade) && (
            <p className="vv-muted">Only an instructor can apply or cancel a regrade.</p>
          )}
          {regrade.state === "preparing" && (
            <p className="vv-muted">The grader is grading the answers again; this preview updates as it goes.</p>
          )}
          <PreviewTable regrade={regrade} titleOf={props.titleOf} />
          {confirming && (
            <ApplyRegradeDialog
              regrade={regrade}
              onClose={() => setConfirming(false)}
              onApply={() =>
                void act(
                  () => applyRegrade(props.placementId, regrade.id),
                  (r) => `Applied: ${regradeCountsText(r)}`,
                )
              }
            />
          )}
        </>
      )}
    </div>
  );
}
