// The hex field's entry: "#1e90ff", "1e90ff" or "#1ef" (lib/color/rgb.ts parseHexInput), its canonical text the
// color itself.
import type { HexColor } from "@volumevisual/quiz-schema";
import { parseHexInput } from "../../../lib/color/rgb.ts";
import type { EntryParse } from "../../../lib/dom/commit-entry.ts";

export function parseHexEntry(text: string): EntryParse<HexColor> {
  const hex = parseHexInput(text);
  return hex ? { value: hex, text: hex } : { error: "Use a color like #1e90ff" };
}
