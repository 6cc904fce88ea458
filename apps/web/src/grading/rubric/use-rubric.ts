// The rubric panel's state: the question's items and the answers' items, loaded for the answers shown, and saves
// that go one after another (a key pressed twice quickly toggles twice, in order). A failed save keeps what the
// grader chose and says what went wrong; nothing typed is lost.
import type { QuestionScore, RubricState } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useRef, useState } from "react";
import { fetchRubric, scoreWithItems } from "./rubric-api.ts";
import { commonItems } from "./rubric-selection.ts";

export interface Draft {
  itemIds: string[];
  adjustment: string;
  feedback: string;
}

export type SaveState = { kind: "idle" } | { kind: "saving" } | { kind: "saved" } | { kind: "error"; message: string };

/** What identifies one state of a score, to tell the panel's own saves from changes made elsewhere. */
export const scoreVersionOf = (score: QuestionScore | null) => `${score?.gradedAt ?? ""}/${score?.points ?? ""}`;

const message = (err: unknown) => (err instanceof Error ? err.message : String(err));

function draftOf(state: RubricState): Draft {
  const [first] = state.answers;
  return {
    itemIds: commonItems(state.answers),
    adjustment: first ? String(first.adjustment) : "0",
    feedback: first?.feedback ?? "",
  };
}

export function useRubric(props: {
  placementId: string;
  questionId: string;
  attemptIds: string[];
  /** Changes when the page's score of the answer changes, to load again. */
  scoreVersion: string;
  onScored: (scores: QuestionScore[]) => void;
}) {
  const { placementId, questionId, scoreVersion } = props;
  const attemptKey = props.attemptIds.join(",");
  const answersKey = `${placementId}/${questionId}/${attemptKey}`;
  // Kept with the answers it is of, so the previous answer's items never show (or save) for the next one.
  const [loaded, setLoaded] = useState<{ key: string; state: RubricState } | null>(null);
  const state = loaded?.key === answersKey ? loaded.state : null;
  const setState = useCallback(
    (update: (s: RubricState | null) => RubricState | null) =>
      setLoaded((l) => {
        // A reply for answers no longer shown changes nothing.
        if (l?.key !== answersKey) return l;
        const next = update(l.state);
        return next ? { key: answersKey, state: next } : null;
      }),
    [answersKey],
  );
  const [loadError, setLoadError] = useState<string | null>(null);
  const [draft, setDraft] = useState<Draft>({ itemIds: [], adjustment: "0", feedback: "" });
  const [save, setSave] = useState<SaveState>({ kind: "idle" });
  const queue = useRef<Promise<unknown>>(Promise.resolve());
  const onScored = useRef(props.onScored);
  useEffect(() => {
    onScored.current = props.onScored;
  });

  const shown = useCallback(
    (next: RubricState) => {
      setLoaded({ key: `${placementId}/${questionId}/${attemptKey}`, state: next });
      setDraft(draftOf(next));
      setSave({ kind: "idle" });
      setLoadError(null);
      return next;
    },
    [placementId, questionId, attemptKey],
  );
  const fetchShown = useCallback(
    () => fetchRubric(placementId, questionId, attemptKey ? attemptKey.split(",") : []),
    [placementId, questionId, attemptKey],
  );
  const load = useCallback(
    () =>
      fetchShown().then(shown, (err: unknown) => {
        setLoadError(message(err));
        return null;
      }),
    [fetchShown, shown],
  );

  useEffect(() => {
    let live = true;
    fetchShown().then(
      (next) => live && shown(next),
      (err: unknown) => live && setLoadError(message(err)),
    );
    return () => {
      live = false;
    };
  }, [fetchShown, shown]);

  // The page's score changed: load again, unless it is the score this panel just saved (the page passing back
  // what onScored gave it), so that a toggle does not reload the panel under the grader's hands.
  const ownScores = useRef(new Set<string>());
  const firstVersion = useRef(scoreVersion);
  useEffect(() => {
    if (scoreVersion === firstVersion.current || ownScores.current.has(scoreVersion)) return;
    firstVersion.current = scoreVersion;
    void load();
  }, [scoreVersion, load]);

  /** Saves the draft for every answer shown (queued behind a save in flight). */
  const submit = useCallback(
    (next: Draft, adjustment: number) => {
      setDraft(next);
      setSave({ kind: "saving" });
      const attemptIds = attemptKey ? attemptKey.split(",") : [];
      const run = queue.current.then(async () => {
        try {
          const { scores } = await scoreWithItems(placementId, questionId, {
            attemptIds,
            itemIds: next.itemIds,
            adjustment,
            feedback: next.feedback,
          });
          setState((s) =>
            s
              ? {
                  ...s,
                  answers: s.answers.map((a) => {
                    // The reply lists the scores in the order the answers were named.
                    const score = scores[attemptIds.indexOf(a.attemptId)];
                    return {
                      ...a,
                      itemIds: next.itemIds,
                      adjustment,
                      feedback: next.feedback,
                      score: score ?? a.score,
                    };
                  }),
                }
              : s,
          );
          setSave({ kind: "saved" });
          for (const sc of scores) ownScores.current.add(scoreVersionOf(sc));
          onScored.current(scores);
        } catch (err) {
          setSave({ kind: "error", message: message(err) });
        }
      });
      queue.current = run;
      return run;
    },
    [placementId, questionId, attemptKey, setState],
  );

  return { state, setState, loadError, draft, setDraft, save, submit, reload: load };
}
