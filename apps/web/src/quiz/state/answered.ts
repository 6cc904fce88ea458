// Whether a question counts as answered, for the navigation marks and the submit confirmation.
import type { AnswerValue, StudentQuestion } from "@volumevisual/quiz-schema";

export function isAnswered(value: AnswerValue | null | undefined): boolean {
  if (!value) return false;
  switch (value.kind) {
    case "single-choice":
      return value.optionId !== null;
    case "multiple-choice":
      return value.optionIds.length > 0;
    case "text":
      return value.text.trim() !== "";
    case "parameter-task":
      return true;
  }
}

/** A question's short label: its title ("Q6"), or its number in this attempt's order. */
export function questionLabel(question: StudentQuestion, index: number): string {
  return question.title ?? `Question ${index + 1}`;
}

/** The labels of questions by id, in the attempt's numbering, for notices ("Q2, Question 5"). */
export function questionLabels(questions: readonly StudentQuestion[], ids: readonly string[]): string {
  return ids
    .map((id) => {
      const i = questions.findIndex((q) => q.id === id);
      return i >= 0 ? questionLabel(questions[i]!, i) : id;
    })
    .join(", ");
}

export function unansweredQuestions(
  questions: readonly StudentQuestion[],
  answers: Readonly<Record<string, AnswerValue>>,
): { question: StudentQuestion; index: number }[] {
  return questions.flatMap((question, index) => (isAnswered(answers[question.id]) ? [] : [{ question, index }]));
}
