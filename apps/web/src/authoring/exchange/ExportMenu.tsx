// Placeholder until export lands.
export function ExportMenu(_: { quizId: string }) {
  return null;
}
