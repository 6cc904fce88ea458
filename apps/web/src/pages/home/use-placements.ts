// The course's placed quizzes (GET /api/placements) for the home page, with a reload after placing one (the list
// stays on screen while it reloads). Keyed by the session where it is used, so a new session starts from loading.
import { PlacementListSchema, type Placement } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useState } from "react";
import { callJson } from "../../lib/http/call-json.ts";

export type PlacementsState =
  { status: "loading" } | { status: "failed"; message: string } | { status: "ready"; placements: Placement[] };

export function usePlacements(courseId: string): { state: PlacementsState; reload: () => void } {
  const [state, setState] = useState<PlacementsState>({ status: "loading" });
  const [generation, setGeneration] = useState(0);
  useEffect(() => {
    const abort = new AbortController();
    callJson(PlacementListSchema, "GET", "/api/placements", undefined, abort.signal).then(
      (list) => setState({ status: "ready", placements: list.placements }),
      (err: unknown) => {
        if (!abort.signal.aborted)
          setState({ status: "failed", message: err instanceof Error ? err.message : String(err) });
      },
    );
    return () => abort.abort();
  }, [courseId, generation]);
  const reload = useCallback(() => setGeneration((g) => g + 1), []);
  return { state, reload };
}
