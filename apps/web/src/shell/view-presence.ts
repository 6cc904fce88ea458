// Whether the page shows a 3D view right now. The header's view hints (InputHints.tsx) explain how to move one, so
// they show only while one is mounted: a route can hold a 3D view on some screens and none on others (a quiz's
// intro and results, a question without a scene), and a per-route flag cannot know which.
import { useEffect, useSyncExternalStore } from "react";

let mounted = 0;
const listeners = new Set<() => void>();
const notify = () => {
  for (const l of listeners) l();
};

/** Counts one 3D view in for as long as the calling component is mounted; returns the function that counts it out. */
export function countThreeDView(): () => void {
  mounted += 1;
  notify();
  let counted = true;
  return () => {
    if (!counted) return;
    counted = false;
    mounted -= 1;
    notify();
  };
}

export const threeDViewCount = (): number => mounted;

export function subscribeThreeDViews(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

/** Call in a component that draws a 3D view. */
export function useThreeDView(): void {
  useEffect(() => countThreeDView(), []);
}

/** True while some 3D view is on the page. */
export function useThreeDViewPresent(): boolean {
  return useSyncExternalStore(
    subscribeThreeDViews,
    () => mounted > 0,
    () => false,
  );
}
