// The authoring pages' gate: while the session loads, a status line; for a student, TA or visitor, who may author
// and the way in for them; for an instructor, the page. The server refuses the routes to anyone else anyway.
import type { SessionInfo } from "@volumevisual/quiz-schema";
import type { ReactNode } from "react";
import { useSession } from "../lib/session/session.ts";
import { Link } from "../router/router.tsx";

export function ForInstructors({ children }: { children: (session: SessionInfo) => ReactNode }) {
  const session = useSession();
  if (session.status === "loading")
    return (
      <main id="main" className="vv-page vv-author">
        <p role="status">Loading…</p>
      </main>
    );
  if (session.session?.role !== "instructor") return <OnlyInstructors signedIn={session.session !== null} />;
  return children(session.session);
}

export function OnlyInstructors({ signedIn }: { signedIn: boolean }) {
  return (
    <main id="main" className="vv-page vv-author">
      <h1>Only instructors author quizzes</h1>
      <p role="alert">
        Writing and publishing quizzes is for the course&apos;s instructors (and content developers in the LMS).
        {signedIn ? " You are signed in with another role." : " You are not signed in."}
      </p>
      <p>
        {signedIn ? (
          <Link href="/">Back to the course&apos;s quizzes</Link>
        ) : (
          <>
            Open VolumeVisual from your course in the LMS as an instructor, or <a href="/sign-in">sign in</a>.
          </>
        )}
      </p>
    </main>
  );
}
