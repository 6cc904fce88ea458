// The development sign-in (apps/api routes/dev-sign-in.ts): pick a name and a role in the demo course. It creates the
// same kind of session an LTI launch does. Signing in goes back where the person came from (`?next=`, only a path of
// this app: shell/return-path.ts), else to the course's home page, and the header shows the new session at once.
// When the server has the development sign-in off (production), this page says how to get in instead.
import { useEffect, useState, type FormEvent } from "react";
import { DevSignInInfoSchema, SessionInfoSchema, type CourseRole, type DevSignInInfo } from "@volumevisual/quiz-schema";
import { callJson } from "../lib/http/call-json.ts";
import { setSession, signOut, useSession } from "../lib/session/session.ts";
import { Link, navigate, useLocation } from "../router/router.tsx";
import { safeReturnPath } from "../shell/return-path.ts";
import { ROLE_LABELS, ROLE_NAMES } from "../shell/role-names.ts";
import "../shell/fields.css";
import "./pages.css";

const ROLE_TEXT: Record<CourseRole, string> = {
  student: "Take the course's quizzes and see your results.",
  ta: "Grade answers and handle regrade requests.",
  instructor: "Write quizzes, place them in the course, release scores.",
};

type Status =
  { kind: "loading" } | { kind: "off" } | { kind: "ready"; info: DevSignInInfo } | { kind: "failed"; message: string };

const messageOf = (err: unknown) => (err instanceof Error ? err.message : String(err));

export function SignIn() {
  const location = useLocation();
  const next = safeReturnPath(new URLSearchParams(location.search).get("next"));
  const session = useSession();
  const current = session.status === "ready" ? session.session : null;
  const [status, setStatus] = useState<Status>({ kind: "loading" });
  const [name, setName] = useState("");
  const [role, setRole] = useState<CourseRole>("student");
  const [busy, setBusy] = useState<false | "in" | "out">(false);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    const abort = new AbortController();
    callJson(DevSignInInfoSchema, "GET", "/api/dev/sign-in", undefined, abort.signal).then(
      (info) => setStatus(info.enabled ? { kind: "ready", info } : { kind: "off" }),
      (err: unknown) => {
        if (!abort.signal.aborted) setStatus({ kind: "failed", message: messageOf(err) });
      },
    );
    return () => abort.abort();
  }, []);

  async function submit(event: FormEvent) {
    event.preventDefault();
    setBusy("in");
    setError(null);
    try {
      const info = await callJson(SessionInfoSchema, "POST", "/api/dev/sign-in", { name, role });
      setSession(info);
      navigate(next ?? "/", { replace: true });
    } catch (err) {
      setError(messageOf(err));
      setBusy(false);
    }
  }

  async function leave() {
    setBusy("out");
    setError(null);
    try {
      await signOut();
    } catch (err) {
      setError(messageOf(err));
    } finally {
      setBusy(false);
    }
  }

  return (
    <main id="main" className="vv-page vv-sign-in">
      <div className="vv-sign-in__card">
        <h1>Sign in</h1>
        {status.kind === "loading" && <p role="status">Loading…</p>}
        {status.kind === "failed" && (
          <p className="vv-notice vv-notice--error" role="alert">
            Could not reach the server: {status.message} Reload the page to try again.
          </p>
        )}
        {status.kind === "off" && (
          <>
            <p>
              Open VolumeVisual from your course in your learning platform (Canvas, Moodle, …): the VolumeVisual link
              your instructor added signs you in and opens its quiz or data set.
            </p>
            <p className="vv-muted">
              Instructors add such links from the platform&apos;s &ldquo;external tool&rdquo; menu; the server&apos;s
              administrator registers VolumeVisual there first. You can <Link href="/study">explore the data sets</Link>{" "}
              without signing in.
            </p>
          </>
        )}
        {status.kind === "ready" && (
          <>
            <h2 className="vv-sign-in__sub">Development sign-in</h2>
            <p className="vv-muted">
              Sign in to <strong>{status.info.course?.title}</strong> with any name, in any role. The same name and role
              sign you in as the same person again.
            </p>
            {current && (
              <div className="vv-notice vv-notice--info vv-sign-in__current" role="status">
                <p>
                  Signed in as <strong>{current.user.displayName}</strong> ({ROLE_NAMES[current.role]}) in{" "}
                  {current.course.title}.
                </p>
                <p className="vv-sign-in__current-actions">
                  <Link className="vv-button vv-button--primary" href={next ?? "/"}>
                    {next ? "Continue" : "Go to your course"}
                  </Link>
                  <button type="button" className="vv-button" onClick={() => void leave()} disabled={busy !== false}>
                    Sign out
                  </button>
                </p>
              </div>
            )}
            <form className="vv-sign-in__form" onSubmit={(e) => void submit(e)} aria-busy={busy !== false}>
              {current && <h3 className="vv-sign-in__again">Sign in as someone else</h3>}
              <label className="vv-field">
                <span className="vv-field__label">Your name</span>
                <input
                  className="vv-input"
                  name="name"
                  value={name}
                  onChange={(e) => setName(e.target.value)}
                  required
                  maxLength={80}
                  autoComplete="name"
                  autoFocus={!current}
                />
              </label>
              <fieldset className="vv-sign-in__roles">
                <legend className="vv-field__label">Role</legend>
                {status.info.roles.map((r) => (
                  <label key={r} className="vv-role-choice">
                    <input type="radio" name="role" value={r} checked={role === r} onChange={() => setRole(r)} />
                    <span>
                      <span className="vv-role-choice__name">{ROLE_LABELS[r]}</span>
                      <span className="vv-role-choice__text">{ROLE_TEXT[r]}</span>
                    </span>
                  </label>
                ))}
              </fieldset>
              {error && (
                <p className="vv-notice vv-notice--error" role="alert">
                  {error}
                </p>
              )}
              <p className="vv-sign-in__submit">
                <button
                  type="submit"
                  className="vv-button vv-button--primary"
                  disabled={busy !== false || name.trim() === ""}
                >
                  {busy === "in" ? "Signing in…" : "Sign in"}
                </button>
                {next && <span className="vv-muted">Then back to {next}</span>}
              </p>
            </form>
          </>
        )}
      </div>
    </main>
  );
}
