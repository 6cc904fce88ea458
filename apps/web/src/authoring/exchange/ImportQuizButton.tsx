// Placeholder until import lands.
export function ImportQuizButton(_: { onImported: (quizId: string) => void }) {
  return null;
}
