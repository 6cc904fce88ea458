// The color picker (ARCHITECTURE.md, "The transfer function editor and the color picker") and its props.
export { ColorPicker } from "./ColorPicker.tsx";
export type { Swatch, SwatchGroup } from "./model/palette.ts";
export { PALETTE } from "./model/palette.ts";
export type { ColorPickerProps } from "./types.ts";
