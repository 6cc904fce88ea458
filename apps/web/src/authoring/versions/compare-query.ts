// Which two versions the versions page compares, as its address says: ?from=N&to=M, where `to` may be "draft"
// (the working copy against a published version). Anything else compares nothing.
export interface Comparison {
  from: number;
  to: number | "draft";
}

const versionNumber = (s: string | null): number | null =>
  s !== null && /^[1-9][0-9]{0,6}$/.test(s) ? Number(s) : null;

export function parseComparison(search: string): Comparison | null {
  const q = new URLSearchParams(search);
  const from = versionNumber(q.get("from"));
  const toText = q.get("to");
  const to = toText === "draft" ? "draft" : versionNumber(toText);
  return from !== null && to !== null && from !== to ? { from, to } : null;
}

export const comparisonQuery = (c: Comparison) => `from=${c.from}&to=${c.to}`;
