// Numbers as a student reads them: data values with as many decimals as the data range calls for (a thousandth of
// the range is resolvable), opacities with two or three; and back, as the editor's number fields read them.
import { format, precisionFixed } from "d3";
import type { EntryParse } from "../../../lib/dom/commit-entry.ts";
import type { DataRange } from "../../../lib/transfer-function/normalize.ts";

const exponent = format(".3~e");

/** A data value, e.g. 120.5 in [0, 255], 1024 in [-1024, 3071], 0.00123 in [0, 0.01]. */
export function formatDataValue(value: number, [min, max]: DataRange): string {
  if (!Number.isFinite(value)) return String(value);
  const span = Math.abs(max - min);
  const magnitude = Math.max(Math.abs(min), Math.abs(max));
  if (span > 0 && (magnitude >= 1e7 || span < 1e-4)) return exponent(value);
  const decimals = span > 0 ? Math.min(6, precisionFixed(span / 1000)) : 2;
  const text = value.toFixed(decimals);
  // "-0.0" reads as a bug.
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** An opacity: 0.35, 0.005, 1. */
export function formatOpacity(opacity: number): string {
  return String(Math.round(opacity * 1000) / 1000);
}

/** A typed number field: any finite number, its canonical text String(n) (".5" is "0.5"). */
export function parseNumberEntry(label: string, text: string): EntryParse<number> {
  const trimmed = text.trim();
  const n = Number(trimmed);
  return trimmed === "" || !Number.isFinite(n) ? { error: `${label}: enter a number` } : { value: n, text: String(n) };
}
