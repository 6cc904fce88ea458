// A server-rendered image of drafted settings for an <img>: asked for a moment after the settings stop changing
// (renders take 1-3 s on a server without a GPU), the previous request cancelled when they change again, and the
// last image kept on screen, marked as out of date, until the new one arrives.
import type { DraftRenderRequest } from "@volumevisual/quiz-schema";
import { useEffect, useRef, useState } from "react";
import { draftRenderRequest, fetchDraftImage } from "./draft-image-api.ts";

export type DraftImageState =
  | { status: "idle"; url: null }
  | { status: "rendering"; url: string | null }
  | { status: "ready"; url: string }
  | { status: "error"; url: string | null; message: string }
  | { status: "invalid"; url: null; message: string };

interface Result {
  /** The request (and try) it answers. */
  key: string;
  url: string | null;
  error: string | null;
}

export function useDraftImage(
  params: unknown,
  mode: DraftRenderRequest["mode"] | null,
  size: DraftRenderRequest["size"],
  debounceMs = 700,
): DraftImageState & { retry: () => void } {
  const [result, setResult] = useState<Result | null>(null);
  const [attempt, setAttempt] = useState(0);
  const urlRef = useRef<string | null>(null);
  const made = mode === null ? null : draftRenderRequest(params, mode, size);
  const request = made && "request" in made ? made.request : null;
  const key = request ? `${attempt}|${JSON.stringify(request)}` : "";

  useEffect(() => {
    if (!key) return;
    const asked = JSON.parse(key.slice(key.indexOf("|") + 1)) as DraftRenderRequest;
    const controller = new AbortController();
    const timer = setTimeout(() => {
      fetchDraftImage(asked, controller.signal).then(
        (blob) => {
          if (controller.signal.aborted) return;
          const url = URL.createObjectURL(blob);
          if (urlRef.current) URL.revokeObjectURL(urlRef.current);
          urlRef.current = url;
          setResult({ key, url, error: null });
        },
        (err: unknown) => {
          if (controller.signal.aborted) return;
          setResult((r) => ({ key, url: r?.url ?? null, error: err instanceof Error ? err.message : String(err) }));
        },
      );
    }, debounceMs);
    return () => {
      clearTimeout(timer);
      controller.abort();
    };
  }, [key, debounceMs]);

  useEffect(
    () => () => {
      if (urlRef.current) URL.revokeObjectURL(urlRef.current);
    },
    [],
  );

  const retry = () => setAttempt((n) => n + 1);
  if (made === null) return { status: "idle", url: null, retry };
  if ("invalid" in made) return { status: "invalid", url: null, message: made.invalid, retry };
  if (result?.key === key)
    return result.error !== null
      ? { status: "error", url: result.url, message: result.error, retry }
      : { status: "ready", url: result.url!, retry };
  return { status: "rendering", url: result?.url ?? null, retry };
}
