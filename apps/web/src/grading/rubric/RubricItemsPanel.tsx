// Rubric items of a text question, for the answer (or the group of answers) being graded: toggle the items the
// answer has (click, or 1-9 then 0 while the panel is `active`), a free adjustment and feedback, the resulting
// points, and adding an item while grading. Instructors also edit (with a preview of who changes), reorder and
// remove items. Each toggle saves at once; the adjustment and feedback save with "Save score". Mounted by the
// question-by-question grading page (apps/web/src/grading/question/), which gets the new scores through onScored.
import type { QuestionScore, RubricItem } from "@volumevisual/quiz-schema";
import { useEffect, useId, useState } from "react";
import { formatPoints } from "../../lib/format/numbers.ts";
import { bridgeKey, useFeedbackBridge, withComment } from "./feedback-bridge.ts";
import { ItemEditor } from "./ItemEditor.tsx";
import { NewItemForm } from "./NewItemForm.tsx";
import { deleteRubricItem, reorderRubricItems } from "./rubric-api.ts";
import { itemIndexForKey, itemKey } from "./rubric-keys.ts";
import { partialCount, parsePoints, selectionPoints, toggled } from "./rubric-selection.ts";
import { RubricItemRow } from "./RubricItemRow.tsx";
import { scoreVersionOf, useRubric } from "./use-rubric.ts";
import "./rubric.css";

export interface RubricItemsPanelProps {
  placementId: string;
  questionId: string;
  /** One answer, or every answer of a group (scored alike). */
  attemptIds: string[];
  score: QuestionScore | null;
  maxPoints: number;
  /** Whether the digit keys are this panel's now. */
  active: boolean;
  onScored: (scores: QuestionScore[]) => void;
}

const why = (err: unknown) => (err instanceof Error ? err.message : String(err));

export function RubricItemsPanel(props: RubricItemsPanelProps) {
  const { placementId, questionId, attemptIds } = props;
  const id = useId();
  const rubric = useRubric({
    placementId,
    questionId,
    attemptIds,
    scoreVersion: scoreVersionOf(props.score),
    onScored: props.onScored,
  });
  const { state, draft, setDraft, save, submit } = rubric;
  const [editing, setEditing] = useState<string | null>(null);
  const [manageError, setManageError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);

  const adjustment = parsePoints(draft.adjustment === "" ? "0" : draft.adjustment);
  const offered = state?.items.filter((i) => i.deletedAt === null) ?? [];
  const maxPoints = state?.maxPoints ?? props.maxPoints;

  function toggle(itemId: string) {
    if (adjustment === null) return;
    void submit({ ...draft, itemIds: toggled(draft.itemIds, itemId) }, adjustment);
  }

  // Digit keys: the page's own handler leaves them to this panel on text questions (grading/question/grading-keys.ts).
  useEffect(() => {
    if (!props.active) return;
    const onKey = (e: KeyboardEvent) => {
      const target = e.target instanceof HTMLElement ? e.target : null;
      const index = itemIndexForKey(
        {
          key: e.key,
          ctrlKey: e.ctrlKey,
          metaKey: e.metaKey,
          altKey: e.altKey,
          target: target && {
            tagName: target.tagName,
            isContentEditable: target.isContentEditable,
            type: (target as HTMLInputElement).type,
          },
        },
        offered.length,
        true,
      );
      const item = index === null ? undefined : offered[index];
      if (!item) return;
      e.preventDefault();
      toggle(item.id);
    };
    window.addEventListener("keydown", onKey);
    return () => window.removeEventListener("keydown", onKey);
  });

  // The comment library of this question inserts into this feedback and saves it as a comment.
  const setBridge = useFeedbackBridge((s) => s.set);
  const clearBridge = useFeedbackBridge((s) => s.clear);
  const key = bridgeKey(placementId, questionId);
  useEffect(() => {
    if (!props.active) return;
    setBridge(key, {
      owner: id,
      feedback: draft.feedback,
      insert: (text) => setDraft((d) => ({ ...d, feedback: withComment(d.feedback, text) })),
    });
  }, [setBridge, key, id, props.active, draft.feedback, setDraft]);
  useEffect(() => (props.active ? () => clearBridge(key, id) : undefined), [clearBridge, key, id, props.active]);

  async function manage(work: () => Promise<unknown>, what: string) {
    setBusy(true);
    setManageError(null);
    try {
      await work();
      await rubric.reload();
    } catch (err) {
      setManageError(`${what} failed: ${why(err)} Try again.`);
    } finally {
      setBusy(false);
    }
  }

  function move(item: RubricItem, delta: -1 | 1) {
    const ids = offered.map((i) => i.id);
    const at = ids.indexOf(item.id);
    const other = ids[at + delta];
    if (other === undefined) return;
    ids[at + delta] = item.id;
    ids[at] = other;
    void manage(() => reorderRubricItems(placementId, questionId, ids), "Moving the item");
  }

  if (rubric.loadError && !state)
    return (
      <section className="vv-rubric" aria-labelledby={`${id}-title`}>
        <h3 id={`${id}-title`}>Rubric items</h3>
        <p role="alert">
          The rubric items could not be loaded: {rubric.loadError}{" "}
          <button type="button" className="vv-button vv-button--small" onClick={() => void rubric.reload()}>
            Try again
          </button>
        </p>
      </section>
    );
  if (!state)
    return (
      <section className="vv-rubric" aria-labelledby={`${id}-title`} aria-busy="true">
        <h3 id={`${id}-title`}>Rubric items</h3>
        <p role="status">Loading the rubric items…</p>
      </section>
    );

  const group = state.answers.length;
  const total = adjustment === null ? null : selectionPoints(state.items, draft.itemIds, adjustment, maxPoints);
  return (
    <section className="vv-rubric" aria-labelledby={`${id}-title`}>
      <h3 id={`${id}-title`}>Rubric items</h3>
      {group > 1 && (
        <p className="vv-muted">
          Scoring {group} answers at once: each gets the items marked, the adjustment and the feedback.
        </p>
      )}
      {state.items.length === 0 ? (
        <p className="vv-muted">No rubric items yet. Add the first one below.</p>
      ) : (
        <ul className="vv-rubric__items" aria-label="Rubric items (press 1-9, 0 to toggle)">
          {state.items.map((item) => {
            const index = offered.indexOf(item);
            return editing === item.id ? (
              <li key={item.id} className="vv-rubric__item">
                <ItemEditor
                  placementId={placementId}
                  item={item}
                  onClose={() => setEditing(null)}
                  onApplied={(result) => {
                    setEditing(null);
                    void rubric.reload().then((next) => {
                      const mine = next?.answers.filter((a) =>
                        result.rescored.some((r) => r.attemptId === a.attemptId),
                      );
                      const scores = mine?.flatMap((a) => (a.score ? [a.score] : [])) ?? [];
                      if (scores.length > 0) props.onScored(scores);
                    });
                  }}
                />
              </li>
            ) : (
              <RubricItemRow
                key={item.id}
                item={item}
                keyLabel={index >= 0 ? itemKey(index) : null}
                applied={draft.itemIds.includes(item.id)}
                partial={partialCount(state.answers, item.id)}
                groupSize={group}
                canEdit={state.canEdit}
                first={index === 0}
                last={index === offered.length - 1}
                busy={busy}
                onToggle={() => toggle(item.id)}
                onEdit={() => setEditing(item.id)}
                onMove={(delta) => move(item, delta)}
                onRemove={() => void manage(() => deleteRubricItem(placementId, item.id), "Removing the item")}
              />
            );
          })}
        </ul>
      )}
      {manageError && (
        <p role="alert" className="vv-admin__error">
          {manageError}
        </p>
      )}
      <NewItemForm
        placementId={placementId}
        questionId={questionId}
        answers={group}
        onCreated={(item, apply) => {
          rubric.setState((s) => (s ? { ...s, items: [...s.items, item] } : s));
          if (apply && adjustment !== null) void submit({ ...draft, itemIds: [...draft.itemIds, item.id] }, adjustment);
        }}
      />
      <form
        className="vv-rubric__score"
        onSubmit={(e) => {
          e.preventDefault();
          if (adjustment !== null) void submit(draft, adjustment);
        }}
      >
        <label htmlFor={`${id}-adjustment`}>Adjustment (points, may be negative)</label>
        <input
          id={`${id}-adjustment`}
          type="text"
          inputMode="decimal"
          value={draft.adjustment}
          aria-invalid={adjustment === null}
          onChange={(e) => setDraft({ ...draft, adjustment: e.target.value })}
        />
        {adjustment === null && (
          <span role="alert" className="vv-admin__error">
            Give the adjustment as a number (e.g. 2 or -1.5); nothing is saved until then.
          </span>
        )}
        <label htmlFor={`${id}-feedback`}>Feedback for the student</label>
        <textarea
          id={`${id}-feedback`}
          rows={4}
          maxLength={10_000}
          value={draft.feedback}
          onChange={(e) => setDraft({ ...draft, feedback: e.target.value })}
        />
        <p className="vv-rubric__total" aria-live="polite">
          Points: <strong>{total === null ? "—" : formatPoints(total)}</strong> of {formatPoints(maxPoints)}
          <span className="vv-muted"> (items and adjustment, kept within 0 and {formatPoints(maxPoints)})</span>
        </p>
        <div className="vv-admin__actions">
          <button type="submit" className="vv-button vv-button--primary" disabled={adjustment === null}>
            Save score
          </button>
          <span role="status" className="vv-muted">
            {save.kind === "saving" ? "Saving…" : save.kind === "saved" ? "Saved." : ""}
          </span>
        </div>
        {save.kind === "error" && (
          <p role="alert" className="vv-admin__error">
            The score was not saved: {save.message} Your choices are kept; press Save score to try again.
          </p>
        )}
      </form>
    </section>
  );
}
