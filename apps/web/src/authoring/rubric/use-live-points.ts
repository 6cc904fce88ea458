// Live points: a while after the author's last edit (debounced, so typing does not send a request per key), ask the
// server what the reference and the starting state earn on each criterion, with the grader's own code. A newer edit
// aborts the request in flight, so an old answer never replaces a newer one. Settings that do not parse yet (a
// half-edited reference) are left out rather than failing the whole request.
import { RenderParamsSchema, type CriterionScores } from "@volumevisual/quiz-schema";
import { useEffect, useState } from "react";
import type { DraftQuestion } from "../question-props.ts";
import { fetchCriterionScores } from "./criterion-scores-api.ts";

export const LIVE_POINTS_DELAY_MS = 400;

/** The settings the editor scores, by the names the points column shows. */
export const SETTING_NAMES = { reference: "Reference", start: "Starting state" } as const;
export type SettingName = keyof typeof SETTING_NAMES;

export type LivePoints =
  | { state: "waiting" }
  | { state: "loading"; last: CriterionScores | null }
  | { state: "done"; result: CriterionScores }
  | { state: "failed"; message: string; last: CriterionScores | null };

export function settingsOf(question: DraftQuestion<"parameter-task">) {
  const settings: Partial<Record<SettingName, unknown>> = {};
  const reference = RenderParamsSchema.safeParse(question.reference);
  if (reference.success) settings.reference = question.reference;
  const start = RenderParamsSchema.safeParse(question.scene?.initial);
  if (start.success) settings.start = question.scene.initial;
  return settings;
}

export function useLivePoints(question: DraftQuestion<"parameter-task">, delayMs = LIVE_POINTS_DELAY_MS) {
  const [points, setPoints] = useState<LivePoints>({ state: "waiting" });
  const [retries, setRetries] = useState(0);
  const body = JSON.stringify({ question, settings: settingsOf(question) });

  useEffect(() => {
    const controller = new AbortController();
    const timer = setTimeout(() => {
      setPoints((p) => ({ state: "loading", last: p.state === "done" ? p.result : "last" in p ? p.last : null }));
      fetchCriterionScores(JSON.parse(body) as Parameters<typeof fetchCriterionScores>[0], controller.signal).then(
        (result) => setPoints({ state: "done", result }),
        (error: unknown) => {
          if (controller.signal.aborted) return;
          const message = error instanceof Error ? error.message : String(error);
          setPoints((p) => ({ state: "failed", message, last: "last" in p ? p.last : null }));
        },
      );
    }, delayMs);
    return () => {
      clearTimeout(timer);
      controller.abort();
    };
  }, [body, delayMs, retries]);

  return { points, retry: () => setRetries((n) => n + 1) };
}
