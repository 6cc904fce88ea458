// The header's end: who is signed in, in which role and course, and Sign out; or, for nobody, Sign in (coming
// back to this page). It reads the shared session (lib/session), so signing in or out anywhere shows here at once.
import { useState } from "react";
import { signOut, useSession } from "../lib/session/session.ts";
import { Link, navigate, useLocation } from "../router/router.tsx";
import { signInPath } from "./return-path.ts";
import { ROLE_LABELS } from "./role-names.ts";
import "./session-controls.css";

export function SessionControls() {
  const session = useSession();
  const location = useLocation();
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  if (session.status === "loading") return <span className="vv-session vv-header__session" aria-hidden="true" />;
  const who = session.session;

  if (!who) {
    if (!session.devSignIn || location.pathname === "/sign-in")
      return <span className="vv-session vv-header__session" />;
    return (
      <span className="vv-session vv-header__session">
        <Link className="vv-button vv-button--small" href={signInPath(location.pathname + location.search)}>
          Sign in
        </Link>
      </span>
    );
  }

  async function leave() {
    setBusy(true);
    setError(null);
    try {
      await signOut();
      navigate("/");
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
    } finally {
      setBusy(false);
    }
  }

  return (
    <span className="vv-session vv-header__session" role="group" aria-label="Signed in">
      <span
        className="vv-session__who"
        title={`${who.user.displayName}, ${ROLE_LABELS[who.role]} in ${who.course.title}`}
      >
        <span className="vv-session__name">{who.user.displayName}</span>
        <span className="vv-session__role">{ROLE_LABELS[who.role]}</span>
        <span className="vv-session__course">{who.course.title}</span>
      </span>
      <button
        type="button"
        className="vv-button vv-button--small vv-button--ghost"
        onClick={() => void leave()}
        disabled={busy}
      >
        {busy ? "Signing out…" : "Sign out"}
      </button>
      {error && (
        <span className="vv-session__error" role="alert">
          {error}
        </span>
      )}
    </span>
  );
}
