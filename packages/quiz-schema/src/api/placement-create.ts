// Placing a quiz in a course from the web app, for courses without an LMS to deep link from (the demo course, a
// department running VolumeVisual standalone): the quizzes the course may place, and what a new placement names.
import { z } from "zod";
import { storableText } from "../text.ts";

/** The longest placement title (what students see in the course's list of quizzes). */
export const PLACEMENT_TITLE_MAX = 200;

export const PlaceableQuizSchema = z.object({
  id: z.string(),
  title: z.string(),
  description: z.string(),
  questionCount: z.number().int(),
  maxScore: z.number(),
  /** `shipped` with VolumeVisual, or `course`: one of this course's own published quizzes. */
  origin: z.enum(["shipped", "course"]),
  /** How many placements of this course open it already. */
  placements: z.number().int().min(0),
});
export type PlaceableQuiz = z.output<typeof PlaceableQuizSchema>;

export const PlaceableQuizListSchema = z.object({ quizzes: z.array(PlaceableQuizSchema) });
export type PlaceableQuizList = z.output<typeof PlaceableQuizListSchema>;

export const NewPlacementSchema = z.object({
  quizId: z.string().trim().min(1, "choose a quiz").max(200),
  /** What students see; empty uses the quiz's own title. */
  title: storableText(z.string().trim().max(PLACEMENT_TITLE_MAX, `at most ${PLACEMENT_TITLE_MAX} characters`)).default(
    "",
  ),
  /** When attempts close; omitted or null for none. A date already past is refused. */
  dueAt: z.iso.datetime({ offset: true }).nullable().optional(),
});
export type NewPlacement = z.output<typeof NewPlacementSchema>;
