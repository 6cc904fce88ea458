// Data the server holds, fetched on mount and whenever `fetcher` changes (make it with useCallback on what it
// depends on), with a `reload` that polling and buttons call. A newer request aborts the one in flight, so a late
// reply never overwrites a newer one; unmounting aborts too. `onData` sees each reply before it is shown.
import { useCallback, useEffect, useRef, useState } from "react";
import { useLatest } from "../dom/use-latest.ts";

export interface Remote<T> {
  data: T | null;
  error: string | null;
  reload: () => Promise<void>;
  /** Shows a value the server returned some other way (the reply of a POST), as if a reload had brought it. */
  show: (next: T) => void;
}

export function useRemote<T>(
  fetcher: (signal: AbortSignal) => Promise<T>,
  onData?: (next: T, previous: T | null) => void,
): Remote<T> {
  const [data, setData] = useState<T | null>(null);
  const [error, setError] = useState<string | null>(null);
  const inFlight = useRef<AbortController | null>(null);
  const last = useRef<T | null>(null);
  const notify = useLatest(onData);

  const show = useCallback(
    (next: T) => {
      notify.current?.(next, last.current);
      last.current = next;
      setData(next);
      setError(null);
    },
    [notify],
  );

  const reload = useCallback((): Promise<void> => {
    inFlight.current?.abort();
    const abort = new AbortController();
    inFlight.current = abort;
    return fetcher(abort.signal).then(show, (err: unknown) => {
      if (!abort.signal.aborted) setError(err instanceof Error ? err.message : String(err));
    });
  }, [fetcher, show]);

  useEffect(() => {
    void reload();
    return () => inFlight.current?.abort();
  }, [reload]);

  return { data, error, reload, show };
}
