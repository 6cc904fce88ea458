// The study component's store (ARCHITECTURE.md, "The study component"): one zustand vanilla store made of slices, a
// React hook on top, and the renderer subscribing outside React. The quiz player joins its own slice:
//   const store = createStudyStore({ deps, extra: createQuizSlice });   // StudyStore<QuizSlice>
import { createStore, type StateCreator, type StoreApi } from "zustand/vanilla";
import type { DatasetDeps } from "../data/dataset-deps.ts";
import { createDatasetSlice, type DatasetSlice } from "./dataset-slice.ts";
import { createUiSlice, type UiPreferences, type UiSlice } from "./ui-slice.ts";
import { createViewerSlice, type ViewerSlice } from "./viewer-slice.ts";

export type StudyState = ViewerSlice & DatasetSlice & UiSlice;
export type StudyStore<Extra = unknown> = StoreApi<StudyState & Extra>;

export interface StudyStoreOptions<Extra> {
  deps: DatasetDeps;
  preferences?: UiPreferences;
  /** Another slice (the quiz attempt's), created with the whole state in view. */
  extra?: StateCreator<StudyState & Extra, [], [], Extra>;
}

export function createStudyStore<Extra = unknown>(options: StudyStoreOptions<Extra>): StudyStore<Extra> {
  return createStore<StudyState & Extra>()((...a) => {
    // Each slice sees the whole state (StudyState & Extra is a StudyState).
    const [set, get, api] = a;
    const viewer = createViewerSlice(set, get, api);
    const dataset = createDatasetSlice(options.deps)(set, get, api);
    const ui = createUiSlice(options.preferences)(set, get, api);
    const extra = options.extra ? options.extra(...a) : ({} as Extra);
    return { ...viewer, ...dataset, ...ui, ...extra };
  });
}
