// Placeholder until the quiz editor lands (owner: the editor helper).
export default function QuizEditorPage(_: { quizId: string }) {
  return null;
}
