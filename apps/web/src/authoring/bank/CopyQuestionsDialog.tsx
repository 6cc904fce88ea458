// Placeholder until the question bank lands.
import type { CourseQuizDraft } from "@volumevisual/quiz-schema";

export function CopyQuestionsDialog(_: {
  quizId: string;
  onCopied: (draft: CourseQuizDraft) => void;
  onClose: () => void;
}) {
  return null;
}
