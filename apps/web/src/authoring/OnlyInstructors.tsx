// What a student or TA (or a visitor) sees on the authoring pages: who may author, and the way in for them.
import { Link } from "../router/router.tsx";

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
