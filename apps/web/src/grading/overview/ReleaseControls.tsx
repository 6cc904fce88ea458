// Release from the overview: one question (its graded scores shown to their students before the whole attempt) or
// every fully graded attempt. Disabled, with the reason beside it, for a TA whose course does not let TAs release;
// the server refuses them anyway (apps/api dashboard/release.ts). Each reply says who released and when.
import type { GradingOverview } from "@volumevisual/quiz-schema";
import { useId, useState } from "react";
import { releaseQuestion, releaseWholePlacement } from "./overview-api.ts";

/** "Dec 16, 2026, 11:18 PM": when a release happened, in the reader's time zone. */
const when = (iso: string) => new Date(iso).toLocaleString(undefined, { dateStyle: "medium", timeStyle: "short" });

export function ReleaseControls(props: { placementId: string; overview: GradingOverview; onReleased: () => void }) {
  const { overview } = props;
  const [questionId, setQuestionId] = useState(overview.questions[0]?.id ?? "");
  const [busy, setBusy] = useState(false);
  const [result, setResult] = useState<{ ok: boolean; text: string } | null>(null);
  const reasonId = useId();
  const allowed = overview.release.allowed;
  const disabledProps = allowed ? {} : { "aria-describedby": reasonId };
  const number = (id: string) => overview.questions.find((q) => q.id === id)?.number ?? id;

  async function act(work: () => Promise<string>) {
    setBusy(true);
    setResult(null);
    try {
      setResult({ ok: true, text: await work() });
      props.onReleased();
    } catch (err) {
      setResult({ ok: false, text: err instanceof Error ? err.message : String(err) });
    } finally {
      setBusy(false);
    }
  }

  return (
    <section className="vv-admin__section" aria-labelledby="release-heading">
      <h2 id="release-heading">Release</h2>
      {!allowed && (
        <p id={reasonId} className="vv-notice vv-notice--info">
          {overview.release.reason}
        </p>
      )}
      <div className="vv-overview__release">
        <label>
          Question{" "}
          <select value={questionId} onChange={(e) => setQuestionId(e.target.value)} disabled={busy}>
            {overview.questions.map((q) => (
              <option key={q.id} value={q.id}>
                Q{q.number} ({q.releasable} to release)
              </option>
            ))}
          </select>
        </label>
        <button
          type="button"
          className="vv-button"
          disabled={!allowed || busy}
          {...disabledProps}
          onClick={() =>
            void act(async () => {
              const r = await releaseQuestion(props.placementId, questionId);
              const whole =
                r.attemptsReleased.length > 0 ? `; ${r.attemptsReleased.length} attempt(s) now released in full` : "";
              const waiting = r.notGraded > 0 ? `; ${r.notGraded} not graded yet` : "";
              return `Q${number(r.questionId)}: ${r.released} score(s) released${waiting}${whole} (by ${r.by.displayName}, ${when(r.at)}).`;
            })
          }
        >
          Release this question
        </button>
        <button
          type="button"
          className="vv-button vv-button--primary"
          disabled={!allowed || busy}
          {...disabledProps}
          onClick={() =>
            void act(async () => {
              const r = await releaseWholePlacement(props.placementId);
              const held = r.notReleased.length > 0 ? `; ${r.notReleased.length} not yet (not fully graded)` : "";
              return `${r.released.length} attempt(s) released${held} (by ${r.by.displayName}, ${when(r.at)}).`;
            })
          }
        >
          Release every fully graded attempt
        </button>
      </div>
      <p role="status" className={result && !result.ok ? "vv-admin__error" : ""}>
        {busy ? "Releasing…" : result?.text}
      </p>
    </section>
  );
}
