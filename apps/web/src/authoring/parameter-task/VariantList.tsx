// Per-student variants (quiz-schema question.ts ParameterVariantSchema, variant.ts): each student gets one,
// chosen from their attempt, and is graded against its reference. Each is added from the workspace's settings.
import type { DraftIssue, RenderParams } from "@volumevisual/quiz-schema";
import { useStudy } from "../../study/store/context.tsx";
import { FieldIssues, issuesUnder } from "./field-issues.tsx";
import {
  parsedParams,
  showsParams,
  withVariantAdded,
  withVariantChanged,
  withVariantPrompt,
  withVariantRemoved,
  type Task,
} from "./task-edits.ts";

export interface VariantListProps {
  question: Task;
  onChange: (next: Task) => void;
  issues: readonly DraftIssue[];
  show: (params: RenderParams) => void;
  ready: boolean;
}

export function VariantList(props: VariantListProps) {
  const current = useStudy((s) => s.params);
  const q = props.question;
  const variants = q.variants ?? [];
  return (
    <section className="vv-pt-section" aria-labelledby={`variants-${q.id}`}>
      <h3 id={`variants-${q.id}`}>Variants</h3>
      <p className="vv-muted vv-pt-hint">
        Optional. Each student gets one variant, chosen from their attempt (the same one every time they open it), and
        is graded against that variant&apos;s reference. A task with variants needs at least two; the first one you add
        comes with the question&apos;s own reference as variant v1. Per-variant rubrics can be written in the quiz file
        only.
      </p>
      <FieldIssues issues={issuesUnder(props.issues, "variants").filter((i) => i.path.length <= 2)} />
      {variants.length > 0 && (
        <ol className="vv-pt-variants">
          {variants.map((v, i) => {
            const same = showsParams(current, v.reference);
            return (
              <li key={i} className="vv-pt-variant" data-testid={`pt-variant-${v.id}`}>
                <div className="vv-pt-variant__head">
                  <strong>{v.id}</strong>
                  <label className="vv-pt-inline">
                    Label (for staff)
                    <input
                      type="text"
                      value={v.label ?? ""}
                      maxLength={200}
                      onChange={(e) => props.onChange(withVariantChanged(q, i, { label: e.currentTarget.value }))}
                    />
                  </label>
                  <span className={`vv-pt-state__same vv-pt-state__same--${same ? "yes" : "no"}`}>
                    {same ? "The workspace shows its reference." : "The workspace differs from its reference."}
                  </span>
                </div>
                <label className="vv-pt-field">
                  Prompt for this variant (empty: the question&apos;s prompt)
                  <textarea
                    className="vv-pt-textarea"
                    rows={2}
                    value={v.prompt ?? ""}
                    onChange={(e) => props.onChange(withVariantPrompt(q, i, e.currentTarget.value))}
                  />
                </label>
                <FieldIssues issues={issuesUnder(props.issues, "variants", i)} />
                <div className="vv-pt-actions">
                  <button
                    type="button"
                    className="vv-button"
                    disabled={!props.ready || !current}
                    onClick={() => current && props.onChange(withVariantChanged(q, i, { reference: current }))}
                  >
                    Use the workspace as its reference
                  </button>
                  <button
                    type="button"
                    className="vv-button"
                    disabled={!props.ready || same || !parsedParams(v.reference)}
                    onClick={() => {
                      const p = parsedParams(v.reference);
                      if (p) props.show(p);
                    }}
                  >
                    Show in workspace
                  </button>
                  <button
                    type="button"
                    className="vv-button vv-button--ghost"
                    aria-label={`Remove variant ${v.id}`}
                    onClick={() => props.onChange(withVariantRemoved(q, i))}
                  >
                    Remove
                  </button>
                </div>
              </li>
            );
          })}
        </ol>
      )}
      <button
        type="button"
        className="vv-button"
        disabled={!props.ready || !current || variants.length >= 20}
        onClick={() => current && props.onChange(withVariantAdded(q, current))}
      >
        Add variant from the workspace
      </button>
    </section>
  );
}
