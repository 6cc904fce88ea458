// The development sign-in (apps/api routes/dev-sign-in.ts): pick a name and a role in the demo course. It creates the
// same kind of session an LTI launch does. When the server has it off (production), this page says how to get in
// instead.
import { useEffect, useState, type FormEvent } from "react";
import {
  DevSignInInfoSchema,
  SessionInfoSchema,
  type CourseRole,
  type DevSignInInfo,
  type SessionInfo,
} from "@volumevisual/quiz-schema";

const ROLE_LABELS: Record<CourseRole, string> = {
  student: "Student",
  ta: "Teaching assistant",
  instructor: "Instructor",
};

type Status =
  | { kind: "loading" }
  | { kind: "off" }
  | { kind: "ready"; info: DevSignInInfo; session: SessionInfo | null }
  | { kind: "failed"; message: string };

async function errorMessage(res: Response): Promise<string> {
  try {
    const body = (await res.json()) as { error?: { message?: string } };
    return body.error?.message ?? `The server answered ${res.status}.`;
  } catch {
    return `The server answered ${res.status}.`;
  }
}

export function SignIn() {
  const [status, setStatus] = useState<Status>({ kind: "loading" });
  const [name, setName] = useState("");
  const [role, setRole] = useState<CourseRole>("student");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    let cancelled = false;
    void (async () => {
      try {
        const res = await fetch("/api/dev/sign-in", { credentials: "same-origin" });
        if (!res.ok) throw new Error(await errorMessage(res));
        const info = DevSignInInfoSchema.parse(await res.json());
        if (!cancelled) setStatus(info.enabled ? { kind: "ready", info, session: info.session } : { kind: "off" });
      } catch (err) {
        if (!cancelled) setStatus({ kind: "failed", message: err instanceof Error ? err.message : String(err) });
      }
    })();
    return () => {
      cancelled = true;
    };
  }, []);

  async function submit(event: FormEvent) {
    event.preventDefault();
    if (status.kind !== "ready") return;
    setBusy(true);
    setError(null);
    try {
      const res = await fetch("/api/dev/sign-in", {
        method: "POST",
        credentials: "same-origin",
        headers: { "content-type": "application/json" },
        body: JSON.stringify({ name, role }),
      });
      if (!res.ok) throw new Error(await errorMessage(res));
      setStatus({ ...status, session: SessionInfoSchema.parse(await res.json()) });
    } catch (err) {
      setError(err instanceof Error ? err.message : String(err));
    } finally {
      setBusy(false);
    }
  }

  async function signOut() {
    if (status.kind !== "ready") return;
    setBusy(true);
    await fetch("/api/session", { method: "DELETE", credentials: "same-origin" });
    setStatus({ ...status, session: null });
    setBusy(false);
  }

  return (
    <main className="sign-in">
      <h1>VolumeVisual</h1>
      {status.kind === "loading" && <p role="status">Loading…</p>}
      {status.kind === "failed" && <p role="alert">Could not reach the server: {status.message}</p>}
      {status.kind === "off" && (
        <p>Open VolumeVisual from your course in Canvas or Moodle to sign in. (The development sign-in is off.)</p>
      )}
      {status.kind === "ready" && (
        <>
          <h2>Development sign-in</h2>
          <p>
            Sign in to <strong>{status.info.course?.title}</strong> with any name, as a student, a teaching assistant or
            an instructor. The same name and role sign you in as the same person again.
          </p>
          {status.session && (
            <p role="status">
              Signed in as <strong>{status.session.user.displayName}</strong> (
              {ROLE_LABELS[status.session.role].toLowerCase()}) in {status.session.course.title}.{" "}
              <button type="button" onClick={() => void signOut()} disabled={busy}>
                Sign out
              </button>
            </p>
          )}
          <form onSubmit={(e) => void submit(e)}>
            <p>
              <label>
                Your name{" "}
                <input
                  name="name"
                  value={name}
                  onChange={(e) => setName(e.target.value)}
                  required
                  maxLength={80}
                  autoComplete="name"
                />
              </label>
            </p>
            <fieldset>
              <legend>Role</legend>
              {status.info.roles.map((r) => (
                <label key={r}>
                  <input type="radio" name="role" value={r} checked={role === r} onChange={() => setRole(r)} />{" "}
                  {ROLE_LABELS[r]}{" "}
                </label>
              ))}
            </fieldset>
            {error && <p role="alert">{error}</p>}
            <p>
              <button type="submit" disabled={busy || name.trim() === ""}>
                Sign in
              </button>
            </p>
          </form>
        </>
      )}
    </main>
  );
}
