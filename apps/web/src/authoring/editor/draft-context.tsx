// The editor's draft store in React: one per page (QuizEditorPage), read with selectors.
import { createContext, type ReactNode, useContext } from "react";
import { useStore } from "zustand";
import type { DraftActions, DraftState, DraftStore } from "../draft/draft-store.ts";

const DraftContext = createContext<DraftStore | null>(null);

export function DraftProvider({ store, children }: { store: DraftStore; children: ReactNode }) {
  return <DraftContext.Provider value={store}>{children}</DraftContext.Provider>;
}

export function useDraftStore(): DraftStore {
  const store = useContext(DraftContext);
  if (!store) throw new Error("useDraft needs a <DraftProvider> above it");
  return store;
}

export function useDraft<T>(selector: (s: DraftState & DraftActions) => T): T {
  return useStore(useDraftStore(), selector);
}
