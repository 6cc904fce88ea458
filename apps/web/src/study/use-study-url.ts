// The address and the store kept in step (the URL contract is state/url-state.ts): /study/<id>?<view
// state> opens that data set in that exact view; every change is written back (replaceState, debounced), so the
// address can be copied at any moment; a pristine view keeps the bare address. Back and forward restore views.
import { useEffect, useRef } from "react";
import { deepEqual } from "../lib/equal/deep-equal.ts";
import { navigate, useLocation } from "../router/router.tsx";
import { studyPath } from "../router/routes.ts";
import { firstStudyDataset } from "./data/catalogue.ts";
import { decodeViewState, encodeViewState, linkVariable } from "./state/url-state.ts";
import type { StudyState, StudyStore } from "./store/study-store.ts";

const WRITE_DELAY_MS = 200;

/** The query for the current state: empty while it is the data set's defaults (a non-default variable stays). */
export function queryFor(s: StudyState): string | null {
  if (!s.params || !s.defaults || !s.dataset || s.load.params !== "ready") return null;
  const pristine = s.viewMode === "side-by-side" && deepEqual(s.params, s.defaults);
  if (!pristine) return encodeViewState({ params: s.params, viewMode: s.viewMode });
  const v = s.variable?.id;
  return v && v !== s.dataset.defaultVariable ? `var=${v}` : "";
}

export function useStudyUrl(store: StudyStore, routeDatasetId: string | null): void {
  const { search } = useLocation();
  /** The query this hook wrote last: seeing it come back is not a navigation. */
  const written = useRef<string | null>(null);

  useEffect(() => {
    let live = true;
    void (async () => {
      const s0 = store.getState();
      await s0.loadCatalogue();
      if (!live) return;
      const s = store.getState();
      if (!routeDatasetId) {
        const first = firstStudyDataset(s.catalogue.datasets);
        if (first) navigate(studyPath(first.id, search), { replace: true });
        return;
      }
      const variable = linkVariable(search);
      const sameData =
        s.load.datasetId === routeDatasetId &&
        s.load.error === null &&
        (variable === null
          ? (s.variable?.id ?? null) === (s.dataset?.defaultVariable ?? null)
          : s.variable?.id === variable);
      if (sameData) {
        const query = search.replace(/^\?/, "");
        if (query !== written.current && s.defaults) {
          written.current = query;
          const restored = decodeViewState(search, s.defaults);
          s.restoreViewState(restored);
        }
        return;
      }
      written.current = search.replace(/^\?/, "");
      await s.openDataset({ id: routeDatasetId, variable }, (defaults) => decodeViewState(search, defaults));
    })();
    return () => {
      live = false;
    };
  }, [store, routeDatasetId, search]);

  useEffect(() => {
    let timer: ReturnType<typeof setTimeout> | null = null;
    const write = () => {
      timer = null;
      const s = store.getState();
      const query = queryFor(s);
      if (query === null || !s.dataset) return;
      if (query === window.location.search.replace(/^\?/, "")) return;
      written.current = query;
      navigate(studyPath(s.dataset.id, query), { replace: true, keepScroll: true });
    };
    const unsubscribe = store.subscribe((s, prev) => {
      if (s.params === prev.params && s.viewMode === prev.viewMode && s.load.params === prev.load.params) return;
      if (timer) clearTimeout(timer);
      timer = setTimeout(write, WRITE_DELAY_MS);
    });
    return () => {
      unsubscribe();
      if (timer) clearTimeout(timer);
    };
  }, [store]);
}
