// Exact entry: "#1e90ff", "1e90ff" or "#1ef". A bad entry says what is wanted and keeps the last good color. Mount
// with a key that changes with `color`.
import type { HexColor } from "@volumevisual/quiz-schema";
import { CommitField } from "../../lib/dom/CommitField.tsx";
import { parseHexEntry } from "./model/hex-entry.ts";

const classes = { field: "vv-cp__hex", input: "vv-cp__input", error: "vv-cp__error" };

export function HexField({
  color,
  disabled,
  onCommit,
}: {
  color: HexColor;
  disabled: boolean;
  onCommit: (color: HexColor) => void;
}) {
  return (
    <CommitField
      label="Hex"
      value={color}
      parse={parseHexEntry}
      onCommit={onCommit}
      disabled={disabled}
      maxLength={9}
      classes={classes}
    />
  );
}
