// Placeholder until the rubric editor lands.
export function RubricEditor(_: unknown) {
  return null;
}
