// The rubric panel's keys as a pure function of a key press: 1-9 toggle the first nine offered items, 0 the tenth
// (the order of RubricItem.position). Never while typing in a field, nor with a modifier held (the browser's and
// assistive technology's shortcuts stay theirs), nor while the panel is not the active one.
import { digitIndex, digitKey, isShortcut, type KeyPress } from "../../lib/dom/shortcut-keys.ts";

/** The key of the item at `index` among the offered ones. */
export const itemKey = digitKey;

/** Which offered item (by index) a key press toggles, or null when the panel does not take it. */
export function itemIndexForKey(e: KeyPress, offered: number, active: boolean): number | null {
  if (!active || !isShortcut(e)) return null;
  return digitIndex(e.key, offered);
}
