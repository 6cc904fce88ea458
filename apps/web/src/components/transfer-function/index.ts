// The transfer function editor (ARCHITECTURE.md, "The transfer function editor and the color picker") and what a host
// needs to wire it: the selection it shares with the color picker, the edits the picker applies to it, and the types of
// its props.
export type { ColorTarget } from "./model/color-target.ts";
export { applyColorToSelection, colorTarget } from "./model/color-target.ts";
export type { ColorMap } from "./model/color-maps.ts";
export { COLOR_MAPS } from "./model/color-maps.ts";
export type { HistogramScale } from "./model/histogram.ts";
export type { KeyLike } from "./model/keyboard.ts";
export { historyKeyAction } from "./model/keyboard.ts";
export type { NodeKind, TfSelection } from "./model/selection.ts";
export { validSelection } from "./model/selection.ts";
export { TransferFunctionEditor } from "./TransferFunctionEditor.tsx";
export type { TransferFunctionEditorProps, UndoControls } from "./types.ts";
