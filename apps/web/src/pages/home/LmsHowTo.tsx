// How quizzes reach a course through an LMS, in a few concrete steps per role: shown on the home page when the
// course has no placement yet.
import type { CourseRole } from "@volumevisual/quiz-schema";

export function LmsHowTo({ role }: { role: CourseRole | null }) {
  if (role === "instructor")
    return (
      <div className="vv-howto">
        <h3>From your LMS</h3>
        <ol>
          <li>
            In a Canvas module or assignment, or a Moodle activity, add an <em>external tool</em> and pick VolumeVisual.
          </li>
          <li>VolumeVisual opens its picker: choose a quiz (or a data set). The LMS saves it as a link.</li>
          <li>
            Students click the link: they are signed in and land in the quiz; scores go back to the LMS gradebook once
            you release them.
          </li>
        </ol>
        <p className="vv-muted">Without an LMS (this course, or VolumeVisual run on its own), place a quiz below.</p>
      </div>
    );
  return (
    <div className="vv-howto">
      <h3>Where quizzes come from</h3>
      <p>
        Your instructor places quizzes in the course. In Canvas or Moodle, each is a VolumeVisual link in a module or an
        assignment: clicking it signs you in and opens the quiz. Quizzes placed here appear in this list as soon as they
        are placed.
      </p>
    </div>
  );
}
