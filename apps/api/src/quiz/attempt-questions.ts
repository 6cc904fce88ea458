// The questions of one attempt: each parameter task with the variant the attempt's seed picks
// (packages/quiz-schema/src/quiz/variant.ts). Everything that shows or grades a question of an attempt reads it
// through these, so the student, the reference image, the grader, a regrade and staff's views agree on the variant.
import { questionForAttempt, type Question, type Quiz } from "@volumevisual/quiz-schema";

/** The quiz as the attempt with `seed` sees it: every question with its variant applied. */
export function quizForAttempt(quiz: Quiz, seed: number): Quiz {
  if (!quiz.questions.some((q) => q.kind === "parameter-task" && q.variants && q.variants.length > 0)) return quiz;
  return { ...quiz, questions: quiz.questions.map((q) => questionForAttempt(q, seed)) };
}

/** One question of the attempt with `seed`, its variant applied, or undefined when the quiz has none by that id. */
export function attemptQuestion(
  questions: ReadonlyMap<string, Question>,
  questionId: string,
  seed: number,
): Question | undefined {
  const q = questions.get(questionId);
  return q && questionForAttempt(q, seed);
}
