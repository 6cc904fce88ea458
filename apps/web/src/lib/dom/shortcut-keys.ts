// Single-key shortcuts (the grading page's n, p, a and digits) as pure functions of a key press, so they are tested
// without a DOM. A shortcut never fires while focus is in a field that takes typed text, nor with a modifier held:
// the browser's and assistive technology's own shortcuts stay theirs.
export interface KeyPress {
  key: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  /** The element that has focus. */
  target: { tagName?: string; isContentEditable?: boolean; type?: string } | null;
}

const TEXT_INPUTS = new Set(["text", "number", "search", "email", "url", "tel", "password", ""]);

/** Whether focus is in a field that takes typed text (a checkbox or a button is not one). */
export function isTyping(target: KeyPress["target"]): boolean {
  if (!target) return false;
  if (target.isContentEditable) return true;
  const tag = (target.tagName ?? "").toUpperCase();
  if (tag === "TEXTAREA" || tag === "SELECT") return true;
  return tag === "INPUT" && TEXT_INPUTS.has((target.type ?? "").toLowerCase());
}

/** Whether a press may be taken as a single-key shortcut at all. */
export const isShortcut = (e: KeyPress): boolean => !(e.ctrlKey || e.metaKey || e.altKey || isTyping(e.target));

/** The index a digit key picks in a list of `count`: 1-9 the first nine, 0 the tenth; null for any other key. */
export function digitIndex(key: string, count: number): number | null {
  if (!/^[0-9]$/.test(key)) return null;
  const index = key === "0" ? 9 : Number(key) - 1;
  return index < count ? index : null;
}

/** The digit key of the item at `index`: "1".."9", "0" for the tenth, none after. */
export const digitKey = (index: number): string | null => (index < 9 ? String(index + 1) : index === 9 ? "0" : null);
