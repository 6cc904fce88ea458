// For nobody signed in: exploring needs no account; quizzes do, and this says how to get to them.
import { Link } from "../../router/router.tsx";

export function SignInInvitation({ devSignIn }: { devSignIn: boolean }) {
  return (
    <section className="vv-home__section" aria-labelledby="came-for-a-quiz">
      <h2 id="came-for-a-quiz">Came for a quiz?</h2>
      <p>
        Open it from your course in Canvas or Moodle: the VolumeVisual link there signs you in and takes you to the
        quiz. Instructors add VolumeVisual to a course from the LMS&apos;s external tool menu.
      </p>
      {devSignIn && (
        <p className="vv-home__staff-actions">
          <Link className="vv-button vv-button--primary" href="/sign-in">
            Sign in to the demo course
          </Link>
          <span className="vv-muted">as a student, a teaching assistant or an instructor.</span>
        </p>
      )}
    </section>
  );
}
