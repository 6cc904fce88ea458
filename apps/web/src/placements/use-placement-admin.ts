// Everything the settings page shows, loaded together and reloadable by part: the placement (settings and
// overrides), the quiz with its keys and rubrics (staff may see them), the accommodations, the attempts, and who
// is signed in (only instructors may change settings and accommodations; TAs grade). Reloading the attempts never
// throws: a failed reload is a notice the page shows with a way to try again (attempts-refresh.ts).
import type { Accommodation, Placement, Quiz, SessionInfo, StaffAttempt } from "@volumevisual/quiz-schema";
import { useCallback, useEffect, useMemo, useState } from "react";
import {
  fetchAccommodations,
  fetchPlacement,
  fetchQuizForStaff,
  fetchSessionInfo,
  fetchStaffAttempts,
} from "../quiz/api/quiz-api.ts";
import { attemptsRefresher, type RefreshNotice } from "./attempts-refresh.ts";

export interface PlacementAdmin {
  placement: Placement;
  quiz: Quiz;
  session: SessionInfo;
  accommodations: Accommodation[];
  attempts: StaffAttempt[];
}

export type AdminState =
  | { status: "loading" }
  | { status: "error"; message: string; httpStatus: number | null }
  | { status: "ready"; data: PlacementAdmin };

async function loadAll(placementId: string): Promise<AdminState> {
  try {
    const [placement, quiz, session, accommodations, attempts] = await Promise.all([
      fetchPlacement(placementId),
      fetchQuizForStaff(placementId),
      fetchSessionInfo(),
      fetchAccommodations(placementId),
      fetchStaffAttempts(placementId),
    ]);
    return { status: "ready", data: { placement, quiz, session, accommodations, attempts } };
  } catch (err) {
    const httpStatus = (err as { status?: number }).status ?? null;
    return { status: "error", message: err instanceof Error ? err.message : String(err), httpStatus };
  }
}

export function usePlacementAdmin(placementId: string) {
  const [state, setState] = useState<AdminState>({ status: "loading" });

  useEffect(() => {
    let live = true;
    void loadAll(placementId).then((next) => {
      if (live) setState(next);
    });
    return () => {
      live = false;
    };
  }, [placementId]);

  const update = useCallback((patch: Partial<PlacementAdmin>) => {
    setState((s) => (s.status === "ready" ? { status: "ready", data: { ...s.data, ...patch } } : s));
  }, []);

  const [refreshNotice, setRefreshNotice] = useState<RefreshNotice | null>(null);
  const reloadAttempts = useMemo(
    () =>
      attemptsRefresher(
        () => Promise.all([fetchStaffAttempts(placementId), fetchAccommodations(placementId)]),
        ([attempts, accommodations]) => update({ attempts, accommodations }),
        setRefreshNotice,
      ),
    [placementId, update],
  );

  return { state, update, reloadAttempts, refreshNotice };
}
