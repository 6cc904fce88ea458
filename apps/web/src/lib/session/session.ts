// Who is signed in, for the header and the landing page. GET /api/dev/sign-in always answers 200 with the current
// session (null for nobody), whether or not the development sign-in is on, so asking never logs a failed request
// (GET /api/session answers 401 to visitors). Read once per page load and shared; signing in or out replaces it
// (setSession), and every component that shows it updates at once, without a reload.
import { DevSignInInfoSchema, type SessionInfo } from "@volumevisual/quiz-schema";
import { useEffect, useSyncExternalStore } from "react";

export interface Who {
  session: SessionInfo | null;
  /** The development sign-in is on (else people sign in from their LMS). */
  devSignIn: boolean;
}

export type SessionState = { status: "loading" } | ({ status: "ready" } & Who);

const LOADING: SessionState = { status: "loading" };
let state: SessionState = LOADING;
let pending: Promise<Who> | null = null;
const listeners = new Set<() => void>();

function publish(who: Who): void {
  state = { status: "ready", ...who };
  for (const listener of listeners) listener();
}

export function fetchSession(): Promise<Who> {
  pending ??= (async () => {
    let who: Who;
    try {
      const res = await fetch("/api/dev/sign-in", { credentials: "same-origin" });
      if (!res.ok) who = { session: null, devSignIn: false };
      else {
        const info = DevSignInInfoSchema.parse(await res.json());
        who = { session: info.session, devSignIn: info.enabled };
      }
    } catch {
      who = { session: null, devSignIn: false };
    }
    // A sign-in or sign-out that answered while this was in flight is newer: keep it.
    if (state.status === "loading") publish(who);
    return state.status === "ready" ? { session: state.session, devSignIn: state.devSignIn } : who;
  })();
  return pending;
}

/** After signing in (the new session) or out (null): tells every component showing who is signed in. */
export function setSession(session: SessionInfo | null): void {
  const devSignIn = state.status === "ready" ? state.devSignIn : false;
  const who = { session, devSignIn };
  pending = Promise.resolve(who);
  publish(who);
}

/** Ends the session on the server (DELETE /api/session), then here; throws when the server could not be reached. */
export async function signOut(): Promise<void> {
  const res = await fetch("/api/session", { method: "DELETE", credentials: "same-origin" });
  // 401: the session had ended already, which is what was asked.
  if (!res.ok && res.status !== 401) throw new Error(`Signing out failed: the server answered ${res.status}.`);
  setSession(null);
}

function subscribe(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

const snapshot = () => state;

export function useSession(): SessionState {
  const current = useSyncExternalStore(subscribe, snapshot, snapshot);
  useEffect(() => {
    void fetchSession();
  }, []);
  return current;
}
