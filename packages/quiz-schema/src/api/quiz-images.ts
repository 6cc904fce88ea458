// The square sizes of a question's reference image and figures (GET /api/attempts/:id/questions/:q/reference.png,
// apps/api/src/routes/quiz-images.ts). A short list keeps the server's disk cache bounded; the web app picks from
// the same list for the size it shows (apps/web/src/quiz/results/sharp-size.ts).
export const QUIZ_IMAGE_SIZES = [128, 256, 512, 768] as const;
export type QuizImageSize = (typeof QUIZ_IMAGE_SIZES)[number];
/** What the quiz player asks for, so what the server renders ahead when a quiz is installed or published. */
export const DEFAULT_QUIZ_IMAGE_SIZE: QuizImageSize = 512;

/** The smallest size of the list with at least `pixels` on a side, or the largest one. */
export function quizImageSizeFor(pixels: number): QuizImageSize {
  return QUIZ_IMAGE_SIZES.find((s) => s >= pixels) ?? QUIZ_IMAGE_SIZES[QUIZ_IMAGE_SIZES.length - 1]!;
}
