// A course role in words, as the header, the sign-in page and the home page say it.
import type { CourseRole } from "@volumevisual/quiz-schema";

/** In a sentence: "signed in as Ada (teaching assistant)". */
export const ROLE_NAMES: Record<CourseRole, string> = {
  student: "student",
  ta: "teaching assistant",
  instructor: "instructor",
};

/** On its own: a label, a badge. */
export const ROLE_LABELS: Record<CourseRole, string> = {
  student: "Student",
  ta: "Teaching assistant",
  instructor: "Instructor",
};
