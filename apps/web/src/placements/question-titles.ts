// Questions by the label staff know them by ("Q6"), for lists that carry only question ids.
import type { Quiz } from "@volumevisual/quiz-schema";

export function questionTitles(quiz: Pick<Quiz, "questions">): (questionId: string) => string {
  const titles = new Map(quiz.questions.map((q) => [q.id, q.title ?? q.id]));
  return (id) => titles.get(id) ?? id;
}
