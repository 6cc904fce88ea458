// Regrades (GET/POST /api/placements/:id/regrades): questions whose rubric or key changed in the quiz file since
// their answers were graded, each with a preview at one click; a form to preview a regrade of one question or all;
// the open preview (RegradePreview.tsx); and the regrades so far. Nothing changes until an instructor applies a
// ready preview, and a person's score is never replaced.
import type { Quiz, Regrade } from "@volumevisual/quiz-schema";
import { useCallback, useState } from "react";
import { useRemote } from "../../lib/poll/use-remote.ts";
import { createRegrade, fetchRegrades } from "../../quiz/api/quiz-api.ts";
import { PastRegrades } from "./PastRegrades.tsx";
import { RegradeForm } from "./RegradeForm.tsx";
import { RegradePreview } from "./RegradePreview.tsx";
import { rubricChangedText } from "./regrade-words.ts";

export function RegradeSection(props: {
  placementId: string;
  quiz: Quiz;
  canEdit: boolean;
  titleOf: (id: string) => string;
  onApplied: () => void;
}) {
  const [openId, setOpenId] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<string | null>(null);
  const { placementId, onApplied } = props;
  const fetcher = useCallback((signal: AbortSignal) => fetchRegrades(placementId, signal), [placementId]);
  const { data: list, error, reload } = useRemote(fetcher);

  async function preview(request: { questionId?: string; reason: string }) {
    setBusy(true);
    setResult(null);
    try {
      const created = await createRegrade(placementId, request);
      setOpenId(created.id);
      void reload();
    } catch (err) {
      setResult(`No preview: ${err instanceof Error ? err.message : String(err)}`);
    } finally {
      setBusy(false);
    }
  }

  const changed = useCallback(
    (r: Regrade) => {
      void reload();
      if (r.state === "applied") onApplied();
    },
    [reload, onApplied],
  );

  return (
    <section className="vv-admin__section" aria-labelledby="regrade-heading">
      <h2 id="regrade-heading">Regrade</h2>
      <p className="vv-muted">
        Grade answers again with the quiz&apos;s current rubrics and keys. A preview shows every change first; scores a
        person gave are kept.
      </p>
      {error && <p role="alert">The regrades could not be loaded: {error}</p>}
      {list && list.rubricChanged.length > 0 && (
        <ul className="vv-regrade__changed" aria-label="Rubrics that changed">
          {list.rubricChanged.map((c) => (
            <li key={c.questionId} className="vv-notice" data-question={c.questionId}>
              <span>{rubricChangedText(props.titleOf(c.questionId), c.attempts)}</span>{" "}
              <button
                type="button"
                className="vv-button vv-button--small"
                disabled={busy}
                onClick={() =>
                  void preview({ questionId: c.questionId, reason: "The rubric changed in the quiz file." })
                }
              >
                Preview regrade
              </button>
            </li>
          ))}
        </ul>
      )}
      <RegradeForm quiz={props.quiz} busy={busy} onPreview={(r) => void preview(r)} />
      <p role="status" className={result ? "vv-admin__error" : ""}>
        {result}
      </p>
      {openId && (
        <RegradePreview
          key={openId}
          placementId={placementId}
          regradeId={openId}
          canEdit={props.canEdit}
          titleOf={props.titleOf}
          onChanged={changed}
          onClose={() => setOpenId(null)}
        />
      )}
      <h3>Regrades so far</h3>
      {list && <PastRegrades regrades={list.regrades} openId={openId} titleOf={props.titleOf} onOpen={setOpenId} />}
    </section>
  );
}
