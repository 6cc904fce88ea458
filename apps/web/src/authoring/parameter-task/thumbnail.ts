// A small picture of what a workspace panel shows now, taken when the author clicks "Use as ...", so the card
// shows the settings it stands for at once (the server's render of them is only a fallback after a reload).
import type { Stage } from "../../study/layout/stage.ts";

const WIDTH = 160;

export function captureThumbnail(stage: Stage, panelId: string): string | null {
  const image = stage.capture(panelId);
  if (!image) return null;
  const full = document.createElement("canvas");
  full.width = image.width;
  full.height = image.height;
  full.getContext("2d")?.putImageData(image, 0, 0);
  const small = document.createElement("canvas");
  small.width = WIDTH;
  small.height = Math.max(1, Math.round((image.height / image.width) * WIDTH));
  small.getContext("2d")?.drawImage(full, 0, 0, small.width, small.height);
  return small.toDataURL("image/png");
}
