// Which still images a question shows (served by routes/quiz-images.ts): a parameter task's reference image, rendered
// from its hidden reference RenderParams, and each figure, rendered from the author's RenderParams. Students get the
// images, never the parameters: the URL names the question and the image, and the server looks the parameters up.
import { createHash } from "node:crypto";
import type { Question, Quiz, QuizImageSize, RenderMode, RenderParams } from "@volumevisual/quiz-schema";

export { DEFAULT_QUIZ_IMAGE_SIZE, QUIZ_IMAGE_SIZES, type QuizImageSize } from "@volumevisual/quiz-schema";

/** Bump when the same parameters should render differently (a renderer change that alters pixels). */
export const QUIZ_IMAGE_REVISION = 1;

/** `reference`, or `figure:<id>`. */
export type QuizImageName = "reference" | `figure:${string}`;

export interface QuizImageSpec {
  name: QuizImageName;
  mode: RenderMode;
  params: RenderParams;
}

/** The images of a question, reference first, then the figures in the author's order. */
export function questionImages(question: Question): QuizImageSpec[] {
  const images: QuizImageSpec[] = [];
  if (question.kind === "parameter-task" && question.referenceImage !== "none")
    images.push({ name: "reference", mode: question.referenceImage, params: question.reference });
  for (const f of question.figures) images.push({ name: `figure:${f.id}`, mode: f.mode, params: f.params });
  return images;
}

export function findQuestionImage(question: Question, name: QuizImageName): QuizImageSpec | undefined {
  return questionImages(question).find((i) => i.name === name);
}

/**
 * The content address of one rendered image: everything that decides its pixels, and nothing else, so an image is
 * kept once however many quiz versions, questions or variants show it (quiz/images/image-store.ts).
 */
export function imageHash(spec: QuizImageSpec, size: QuizImageSize): string {
  return createHash("sha256")
    .update(JSON.stringify([QUIZ_IMAGE_REVISION, spec.mode, size, spec.params]))
    .digest("hex");
}

/** Every image of a quiz, in question order: what a test renders, and what a cache warmer would. */
export function quizImages(quiz: Quiz): { questionId: string; spec: QuizImageSpec }[] {
  return quiz.questions.flatMap((q) => questionImages(q).map((spec) => ({ questionId: q.id, spec })));
}

/**
 * Every image any attempt of a quiz can be shown: each question's figures, and its reference image in each of its
 * variants (an attempt's seed picks one, quiz-schema quiz/variant.ts). What is rendered ahead when a quiz is
 * installed or published (quiz/images/prepare-images.ts), so no student waits for a first render.
 */
export function everyQuizImage(quiz: Quiz): { questionId: string; spec: QuizImageSpec }[] {
  return quiz.questions.flatMap((q) => {
    if (q.kind !== "parameter-task" || !q.variants || q.variants.length === 0)
      return questionImages(q).map((spec) => ({ questionId: q.id, spec }));
    return q.variants.flatMap((v, i) =>
      questionImages({ ...q, variants: undefined, reference: v.reference })
        // The figures are the same in every variant: once is enough.
        .filter((spec) => i === 0 || spec.name === "reference")
        .map((spec) => ({ questionId: q.id, spec })),
    );
  });
}
