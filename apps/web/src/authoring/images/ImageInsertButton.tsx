// Placeholder until course images land.
export function ImageInsertButton(_: { onInsert: (markdown: string) => void }) {
  return null;
}
