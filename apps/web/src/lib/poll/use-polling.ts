// Asking the server again on a timer while something runs there (a grading job, a regrade's preview). The next
// tick is set only after the previous refresh has settled, so slow replies never pile up; a hidden tab skips its
// refreshes (it catches up on the next tick once shown); the timer stops when `active` turns false and on unmount.
import { useEffect } from "react";
import { useLatest } from "../dom/use-latest.ts";

export function usePolling(active: boolean, intervalMs: number, refresh: () => Promise<unknown>): void {
  const latest = useLatest(refresh);
  useEffect(() => {
    if (!active) return;
    let stopped = false;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const tick = async () => {
      if (document.visibilityState !== "hidden") {
        try {
          await latest.current();
        } catch {
          // A failed refresh is tried again on the next tick; the caller shows its own error.
        }
      }
      if (!stopped) timer = setTimeout(() => void tick(), intervalMs);
    };
    timer = setTimeout(() => void tick(), intervalMs);
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, [active, intervalMs, latest]);
}
