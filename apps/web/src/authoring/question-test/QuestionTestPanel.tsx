// Placeholder until the question test panel lands.
export function QuestionTestPanel(_: unknown) {
  return null;
}
